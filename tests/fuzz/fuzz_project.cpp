// libFuzzer entry for the .motionevo reader and the evolution state the app restores from it:
// any bytes must give a project or an error, never a crash, a sanitizer report, a leak or a
// hang. A project that reads must write and read back to an equal Project; when its history
// and library open as a session, that session stored, written, read and opened again must
// store the same JSON and hold the same generations and library.
//
// Why the JSON and not FilterSettings: a ground level of NaN is how "estimate it" is held,
// and NaN != NaN, so settings are compared as the JSON storeSession() writes (null there).

#include "libevo/io/projectfile.h"
#include "libevo/io/sessionfile.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>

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

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    const QByteArray text = QByteArray::fromRawData(reinterpret_cast<const char*>(data), qsizetype(size));
    auto project = evo::readProject(text, QStringLiteral("fuzz.motionevo"));
    if (!project) {
        REQUIRE(!project.error().message.isEmpty()); // every error must say what was expected
        return 0;
    }
    REQUIRE(project->input.validate().ok());
    auto again = evo::readProject(evo::writeProject(project.value()), QStringLiteral("again.motionevo"));
    REQUIRE(again.ok());
    REQUIRE(again.value() == project.value());

    auto session = evo::openSession(project.value());
    if (!session) {
        REQUIRE(!session.error().message.isEmpty());
        return 0;
    }
    evo::Project stored = project.value();
    evo::storeSession(session.value(), stored);
    auto reread = evo::readProject(evo::writeProject(stored), QStringLiteral("stored.motionevo"));
    REQUIRE(reread.ok());
    auto reopened = evo::openSession(reread.value());
    REQUIRE(reopened.ok());
    REQUIRE(reopened->generations() == session->generations());
    REQUIRE(reopened->library() == session->library());
    REQUIRE(reopened->current() == session->current());
    REQUIRE(reopened->ga == session->ga);
    evo::Project restored = reread.value();
    evo::storeSession(reopened.value(), restored);
    REQUIRE(restored.evolution == stored.evolution);
    return 0;
}
