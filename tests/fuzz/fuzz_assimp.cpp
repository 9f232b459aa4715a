// libFuzzer entry for the Assimp import (FBX, glTF 2.0 / GLB, Collada): any bytes must give a
// valid clip or an error, never a crash, a sanitizer report or a hang. The format comes from
// the input's magic (so the shared clips keep theirs), else from its first byte. A clip that
// imports must also survive what the app does next: it is embedded in a project as BVH, so
// it must write as BVH and read back equal.
//
// The file name points into a folder that does not exist, so a glTF's relative buffer URIs
// resolve to nothing instead of to whatever lies in the fuzzer's working directory.
//
// Assimp is Debian's 5.2.5, not ours: some inputs crash it, hang it or make it ask for
// gigabytes, which the app survives because it runs Assimp in the import helper
// (libevo/io/importhelper.h; tests/io/test_importhelper.cpp checks the inputs found). So each
// input is first parsed by Assimp alone in a forked child with a time and memory budget;
// an input that kills that child is Assimp's fault and skipped (counted, reported at exit).
// The rest, which Assimp survives, are imported here, where a fault is ours.

#include "libevo/io/assimpformat.h"
#include "libevo/io/bvhformat.h"

#include <sanitizer/common_interface_defs.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <csignal>
#include <fstream>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

// Aborts, naming the property that failed (libFuzzer saves the input).
void require(bool condition, const char* what)
{
    if (condition)
        return;
    std::fprintf(stderr, "property failed: %s\n", what);
    std::abort();
}
#define REQUIRE(condition) require((condition), #condition)

// Motion::operator== also compares the frame count the (channels, frames, frame time)
// constructor stores, which the BVH reader's (channels, frame time, values) one leaves 0:
// two equal motions built the two ways compare unequal, so compare what they hold.
bool sameMotion(const evo::Motion& a, const evo::Motion& b)
{
    return a.channelCount() == b.channelCount() && a.frameTime() == b.frameTime() && a.values() == b.values();
}

QString extensionFor(const QByteArray& bytes)
{
    if (bytes.startsWith("glTF"))
        return QStringLiteral("glb");
    if (bytes.startsWith("Kaydara FBX Binary") || bytes.startsWith("; FBX") || bytes.contains("FBXHeaderExtension"))
        return QStringLiteral("fbx");
    if (bytes.contains("<COLLADA"))
        return QStringLiteral("dae");
    if (bytes.contains("\"asset\""))
        return QStringLiteral("gltf");
    static const char* const byFirstByte[] = {"fbx", "glb", "gltf", "dae"};
    return QString::fromLatin1(byFirstByte[bytes.isEmpty() ? 0 : uchar(bytes[0]) % 4]);
}

constexpr int kParsed = 0;
constexpr int kRefused = 3; // Assimp (or our checks before it) returned an error
constexpr unsigned kParseSeconds = 60;
constexpr long kParseMemoryBytes = 1L << 30;

long virtualMemoryBytes()
{
    std::ifstream statm("/proc/self/statm");
    long pages = 0;
    statm >> pages;
    return pages * sysconf(_SC_PAGESIZE);
}

int skippedInputs = 0;
void reportSkipped()
{
    std::fprintf(stderr, "fuzz_assimp: %d inputs crashed, hung or exhausted Assimp itself (skipped)\n", skippedInputs);
}

// Whether Assimp alone survives the input: parsed or refused with an error, within
// kParseSeconds and kParseMemoryBytes of new address space.
bool assimpSurvives(const QByteArray& bytes, const QString& fileName)
{
    std::fflush(nullptr);
    const pid_t child = fork();
    if (child < 0) {
        std::perror("fork");
        std::abort();
    }
    if (child == 0) {
        // The time budget first, so a child that blocks on anything at all is still ended;
        // no crash report or crash file from the fuzzer or the sanitizers: the parent judges
        // by how the child ends. (The fuzzer's own SIGALRM handler would ignore the alarm.)
        for (int signal : {SIGALRM, SIGSEGV, SIGBUS, SIGABRT, SIGFPE, SIGILL}) {
            struct sigaction action = {};
            action.sa_handler = SIG_DFL;
            sigaction(signal, &action, nullptr);
        }
        alarm(kParseSeconds);
        __sanitizer_set_death_callback(nullptr);
        const int null = open("/dev/null", O_WRONLY);
        dup2(null, STDERR_FILENO);
        dup2(null, STDOUT_FILENO);
        // The sanitizer's shadow memory is already mapped: budget what is mapped from here on.
        const rlim_t limit = rlim_t(virtualMemoryBytes() + kParseMemoryBytes);
        const rlimit memory{limit, limit};
        setrlimit(RLIMIT_AS, &memory);
        _exit(evo::parseWithAssimp(bytes, fileName).ok() ? kParsed : kRefused);
    }
    int status = 0;
    while (waitpid(child, &status, 0) < 0) {
    }
    const bool survived = WIFEXITED(status) && (WEXITSTATUS(status) == kParsed || WEXITSTATUS(status) == kRefused);
    if (!survived && skippedInputs++ == 0)
        std::atexit(reportSkipped);
    return survived;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    const QByteArray bytes(reinterpret_cast<const char*>(data), qsizetype(size));
    evo::ReadOptions options;
    options.fileName = QStringLiteral("/nonexistent-fuzz-folder/input.") + extensionFor(bytes);
    if (!assimpSurvives(bytes, options.fileName))
        return 0;
    auto result = evo::readWithAssimp(bytes, options);
    if (!result) {
        REQUIRE(!result.error().message.isEmpty()); // every error must say what was expected
        return 0;
    }
    REQUIRE(result->clip.validate().ok());
    REQUIRE(!result->takes.isEmpty());
    auto bvh = evo::readBvh(evo::writeBvh(result->clip), QStringLiteral("import.bvh"));
    REQUIRE(bvh.ok());
    REQUIRE(bvh->clip.skeleton == result->clip.skeleton);
    REQUIRE(sameMotion(bvh->clip.motion, result->clip.motion));
    return 0;
}
