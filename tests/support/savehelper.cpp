// evo_savehelper MODE PATH CLIP: saves version 1, 0, 1, 0 … of a project (MODE "project") or a
// motion file (MODE "bvh", "fbx", "glb"; PATH has that extension) to PATH until killed. After the
// first save it prints "saved MS" (the milliseconds that save took) so the test can spread its
// kills over the time of a save. Used by test_atomicsave's kill tests.

#include "tests/support/saveversions.h"

#include <QCoreApplication>
#include <QElapsedTimer>

#include <cstdio>

int main(int argc, char* argv[])
{
    QCoreApplication app(argc, argv);
    if (argc != 4) {
        std::fprintf(stderr, "usage: evo_savehelper project|bvh|fbx|glb PATH CLIP\n");
        return 2;
    }
    const QString mode = QString::fromLocal8Bit(argv[1]);
    const QString path = QString::fromLocal8Bit(argv[2]);
    const evo::Clip clip = evo::test::longClip(QString::fromLocal8Bit(argv[3]));
    if (clip.motion.frameCount() == 0) {
        std::fprintf(stderr, "evo_savehelper: cannot read %s\n", argv[3]);
        return 1;
    }
    const evo::Project projects[2] = {evo::test::projectVersion(clip, 0), evo::test::projectVersion(clip, 1)};
    const evo::Clip clips[2] = {evo::test::clipVersion(clip, 0), evo::test::clipVersion(clip, 1)};
    for (long i = 1;; ++i) {
        QElapsedTimer timer;
        timer.start();
        const int v = int(i % 2);
        const evo::Status s = mode == QLatin1String("project") ? evo::saveProject(path, projects[v])
                                                               : evo::writeMotionFile(path, clips[v]);
        if (!s) {
            std::fprintf(stderr, "evo_savehelper: %s\n", qUtf8Printable(s.error().toString()));
            return 1;
        }
        if (i == 1) {
            std::printf("saved %lld\n", static_cast<long long>(timer.elapsed()));
            std::fflush(stdout);
        }
    }
}
