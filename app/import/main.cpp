// motionevo-import: reads one FBX, glTF or Collada file with Assimp, in a process of its own,
// for the app and the CLI (libevo/io/importhelper.h has the protocol). Usage:
//   motionevo-import FILE_NAME [TAKE] < file-bytes > answer
// Exit code 0 with an answer (a clip or an import error) on stdout; 2 on a usage error.
// Anything else (a crash inside Assimp, the memory limit) the caller reports as such.

#include "libevo/io/assimpformat.h"
#include "libevo/io/importhelper.h"

#include <QByteArray>
#include <QFile>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <new>

#include <sys/resource.h>
#include <unistd.h>

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

// $MOTIONEVO_IMPORT_MEMORY_MB if set, else three quarters of the machine's memory and at
// least 2 GiB: a malformed file that makes Assimp ask for more fails here (std::bad_alloc)
// before the system starts swapping the app out or its out-of-memory killer picks a process.
qint64 memoryLimitBytes()
{
    bool set = false;
    const qint64 megabytes = qEnvironmentVariableIntValue("MOTIONEVO_IMPORT_MEMORY_MB", &set);
    if (set && megabytes > 0)
        return megabytes << 20;
    const long pages = sysconf(_SC_PHYS_PAGES);
    const long pageSize = sysconf(_SC_PAGESIZE);
    const qint64 physical = pages > 0 && pageSize > 0 ? qint64(pages) * pageSize : 0;
    return std::max<qint64>(physical / 4 * 3, qint64(2) << 30);
}

void limitResources(qint64 memoryBytes)
{
    const rlimit noCore{0, 0};
    setrlimit(RLIMIT_CORE, &noCore); // a crash is reported to the caller; no core file
    if (kAddressSanitizer) {
        // A crash inside Assimp ends the helper by its signal, as in a release build, rather
        // than through the sanitizer's report (which stays on for what it finds itself).
        for (int signal : {SIGSEGV, SIGBUS}) {
            struct sigaction action = {};
            action.sa_handler = SIG_DFL;
            sigaction(signal, &action, nullptr);
        }
    } else {
        // (AddressSanitizer reserves terabytes of address space up front: no limit there.)
        const rlimit memory{rlim_t(memoryBytes), rlim_t(memoryBytes)};
        setrlimit(RLIMIT_AS, &memory);
    }
}

bool writeAll(int fd, const QByteArray& bytes)
{
    qint64 done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.constData() + done, size_t(bytes.size() - done));
        if (n < 0)
            return false;
        done += n;
    }
    return true;
}

} // namespace

int main(int argc, char* argv[])
{
    if (argc < 2 || argc > 3) {
        std::fprintf(stderr, "usage: %s FILE_NAME [TAKE] < file > answer\n", evo::kImportHelperName);
        return 2;
    }
    const qint64 memoryBytes = memoryLimitBytes();
    limitResources(memoryBytes);
    // Only the answer goes to the real stdout: anything a library prints goes to stderr.
    const int answerFd = dup(STDOUT_FILENO);
    dup2(STDERR_FILENO, STDOUT_FILENO);

    evo::ReadOptions options;
    options.fileName = QString::fromLocal8Bit(argv[1]);
    if (argc == 3)
        options.take = QString::fromLocal8Bit(argv[2]);
    const QString limit = memoryBytes < (qint64(1) << 30)
                              ? QStringLiteral("%1 MiB").arg(memoryBytes >> 20)
                              : QStringLiteral("%1 GiB").arg(double(memoryBytes) / double(qint64(1) << 30), 0, 'f', 1);
    const QString outOfMemory =
        QStringLiteral("cannot import: the file needs more memory than an import may use (%1); it is probably damaged").arg(limit);
    evo::Result<evo::LoadedClip> result = evo::Error{options.fileName, 0, outOfMemory};
    try {
        QFile input;
        if (!input.open(stdin, QIODevice::ReadOnly)) {
            std::fprintf(stderr, "%s: cannot read the standard input\n", evo::kImportHelperName);
            return 2;
        }
        result = evo::readWithAssimp(input.readAll(), options);
        // Assimp catches the std::bad_alloc of its own allocations and reports its name.
        if (!result && result.error().message.contains(QLatin1String("bad_alloc")))
            result = evo::Error{options.fileName, 0, outOfMemory};
    } catch (const std::bad_alloc&) {
        result = evo::Error{options.fileName, 0, outOfMemory};
    }
    return writeAll(answerFd, evo::encodeImport(result)) ? 0 : 1;
}
