// Files written whole or not at all (dem/atomic_file.hpp): a write that fails - here at the
// process's file-size limit, as on a full disk - throws WriteError naming the file, leaves the
// file that was there unchanged and no .tmp behind.
#include "dem/atomic_file.hpp"
#include "dem/errors.hpp"
#include "dem/system.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <sys/resource.h>
#include <unistd.h>

using namespace dem;

namespace {
std::string slurp(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}
bool exists(const std::string& path) { return ::access(path.c_str(), F_OK) == 0; }

// RLIMIT_FSIZE for the scope; SIGXFSZ ignored so that write() returns EFBIG instead of killing us
struct FileSizeLimit {
    rlimit old{};
    void (*oldHandler)(int);
    explicit FileSizeLimit(rlim_t bytes) {
        getrlimit(RLIMIT_FSIZE, &old);
        oldHandler = std::signal(SIGXFSZ, SIG_IGN);
        rlimit r = old;
        r.rlim_cur = bytes;
        setrlimit(RLIMIT_FSIZE, &r);
    }
    ~FileSizeLimit() {
        setrlimit(RLIMIT_FSIZE, &old);
        std::signal(SIGXFSZ, oldHandler);
    }
};
}  // namespace

TEST(AtomicFile, AFailedWriteKeepsTheOldFileAndLeavesNoTmp) {
    const std::string path = ::testing::TempDir() + "libdem_atomic.dat";
    writeFileAtomically(path, "the good file\n", true);
    ASSERT_EQ(slurp(path), "the good file\n");
    {
        FileSizeLimit limit(4096);
        const std::string big(1 << 20, 'x');
        try {
            writeFileAtomically(path, big, true);
            ADD_FAILURE() << "a 1 MiB write under a 4 KiB file-size limit succeeded";
        } catch (const WriteError& e) {
            EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
        }
    }
    EXPECT_EQ(slurp(path), "the good file\n");
    EXPECT_FALSE(exists(path + ".tmp"));
    std::remove(path.c_str());
}

TEST(AtomicFile, AMissingFolderIsAWriteError) {
    EXPECT_THROW(writeFileAtomically("/nonexistent-folder-of-libdem/x.dat", "x"), WriteError);
}

TEST(AtomicFile, ACheckpointThatCannotBeWrittenLeavesTheLastOne) {
    SystemConfig cfg;
    cfg.log = [](const std::string&) {};
    System sys(cfg);
    const int steel = sys.materials().add({"steel", 2.7e6, 0.3, 7400});
    PairProperties pp;
    sys.materials().setDefaultPair(pp);
    for (int i = 0; i < 2000; ++i) sys.addParticle(Vec3(0.003 * (i % 40), 0.003 * (i / 40), 0), 1e-3, steel);
    sys.step(1);
    const std::string path = ::testing::TempDir() + "libdem_atomic.ck";
    sys.writeCheckpoint(path);
    const std::string good = slurp(path);
    ASSERT_GT(good.size(), 100000u);
    sys.step(1);
    {
        FileSizeLimit limit(good.size() / 2);
        EXPECT_THROW(sys.writeCheckpoint(path), WriteError);
    }
    EXPECT_EQ(slurp(path), good);
    EXPECT_FALSE(exists(path + ".tmp"));
    std::remove(path.c_str());
}
