// Writing a whole file so that a reader sees either the old file or the new one, never a part:
// the data go to path + ".tmp", which is renamed over path only once every byte is written (and,
// when durable, flushed to the disk with fsync, file and folder, so that a crash of the machine
// after the rename cannot leave an empty or short file behind a complete name).
// Every failure throws dem::WriteError naming the file and the reason, after removing the .tmp.
#pragma once

#include <string>

namespace dem {

void writeFileAtomically(const std::string& path, const std::string& data, bool durable = false);

}  // namespace dem
