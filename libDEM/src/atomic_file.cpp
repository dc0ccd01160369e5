#include "dem/atomic_file.hpp"

#include "dem/errors.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace dem {

namespace {

std::string folderOf(const std::string& path) {
    const auto k = path.find_last_of('/');
    if (k == std::string::npos) return ".";
    return k == 0 ? "/" : path.substr(0, k);
}

[[noreturn]] void fail(const std::string& tmp, const std::string& path, const char* step, int err) {
    ::unlink(tmp.c_str());
    throw WriteError("writing '" + path + "' failed (" + step + " '" + tmp + "': " + std::strerror(err) +
                     "); the file is unchanged");
}

}  // namespace

void writeFileAtomically(const std::string& path, const std::string& data, bool durable) {
    const std::string tmp = path + ".tmp";
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) {
        const int err = errno;
        throw WriteError("cannot write '" + path + "' (open '" + tmp + "': " + std::strerror(err) + ")");
    }
    const char* p = data.data();
    std::size_t left = data.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            // write() returns 0 or sets EFBIG / ENOSPC when the disk or the size limit is reached
            const int err = n < 0 ? errno : ENOSPC;
            ::close(fd);
            fail(tmp, path, "write", err);
        }
        p += n;
        left -= static_cast<std::size_t>(n);
    }
    if (durable && ::fsync(fd) != 0) {
        const int err = errno;
        ::close(fd);
        fail(tmp, path, "fsync", err);
    }
    if (::close(fd) != 0) fail(tmp, path, "close", errno);
    if (std::rename(tmp.c_str(), path.c_str()) != 0) fail(tmp, path, "rename to the final name", errno);
    if (durable) {
        // the rename itself is durable once the folder's entry is on the disk
        const int dfd = ::open(folderOf(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        if (dfd >= 0) {
            ::fsync(dfd);
            ::close(dfd);
        }
    }
}

}  // namespace dem
