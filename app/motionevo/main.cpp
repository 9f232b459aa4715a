// motionevo: the desktop application. Argument parsing only.

#include "ui/document.h"
#include "ui/mainwindow.h"
#include "ui/populationview.h"
#include "ui/render/playback.h"
#include "ui/render/tileview.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QIcon>
#include <QImage>
#include <QElapsedTimer>
#include <QTimer>

#include <cstdio>
#include <functional>
#include <memory>

namespace {

// Calls `then` once the population view has a generation: now, or after breeding the first.
void whenPopulated(evo::MainWindow& window, const std::function<void()>& then)
{
    evo::PopulationView* population = window.populationView();
    if (!population->session() || population->session()->current() >= 0) {
        then();
        return;
    }
    auto fired = std::make_shared<bool>(false); // once: later messages (a warning) must not repeat it
    QObject::connect(population, &evo::PopulationView::busyChanged, &window, [then, fired](bool busy, const QString&) {
        if (!busy && !*fired) {
            *fired = true;
            then();
        }
    });
    population->breed();
}

} // namespace

int main(int argc, char* argv[])
{
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("MotionEvo"));
    QApplication::setApplicationName(QStringLiteral("MotionEvo"));
    QApplication::setApplicationVersion(QStringLiteral(MOTIONEVO_VERSION));
    QApplication::setDesktopFileName(QStringLiteral("org.motionevo.motionevo")); // the installed .desktop entry
    QApplication::setWindowIcon(QIcon::fromTheme(QStringLiteral("motionevo"), QIcon(QStringLiteral(":/icons/motionevo.png"))));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Interactive evolutionary design of motion variants."));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                        QStringLiteral("Save a picture of the window to OUT.png and quit."),
                                        QStringLiteral("OUT.png"));
    const QCommandLineOption view(QStringLiteral("view"), QStringLiteral("Open on the editor or the population view."),
                                  QStringLiteral("editor|population"), QStringLiteral("editor"));
    const QCommandLineOption benchRender(QStringLiteral("bench-render"),
                                         QStringLiteral("Play the population for SECONDS, print {\"fps\", \"characters\", \"frames\"} as JSON and quit."),
                                         QStringLiteral("SECONDS"));
    const QCommandLineOption take({QStringLiteral("t"), QStringLiteral("take")},
                                  QStringLiteral("Animation to open from a motion file with several (name or 0-based index)."),
                                  QStringLiteral("NAME|INDEX"));
    parser.addOptions({screenshot, view, benchRender, take});
    parser.addPositionalArgument(QStringLiteral("FILE"),
                                 QStringLiteral("Project or motion file to open (default: the bundled walk project)."));
    parser.process(app);
    const QString viewName = parser.value(view);
    if (viewName != QLatin1String("editor") && viewName != QLatin1String("population")) {
        std::fprintf(stderr, "motionevo: --view: expected editor or population, not %s\n", qUtf8Printable(viewName));
        return 2;
    }

    double benchSeconds = 0.0;
    if (parser.isSet(benchRender)) {
        bool ok = false;
        benchSeconds = parser.value(benchRender).toDouble(&ok);
        if (!ok || !(benchSeconds > 0.0) || benchSeconds > 3600.0) {
            std::fprintf(stderr, "motionevo: --bench-render: expected a number of seconds (0 to 3600], not %s\n",
                         qUtf8Printable(parser.value(benchRender)));
            return 2;
        }
    }

    evo::MainWindow window;
    const bool benching = benchSeconds > 0.0;
    const bool shooting = parser.isSet(screenshot) || benching;
    const QStringList files = parser.positionalArguments();
    bool opened = false;
    if (files.isEmpty() && !shooting)
        opened = window.offerRecovery();
    if (!opened) {
        const QString file = files.value(0, QStringLiteral(":/samples/walk.motionevo"));
        const QString takeName = parser.value(take);
        if (!takeName.isEmpty()) {
            // An unknown take is a usage error, as in motionevo-cli: say which there are.
            // The file is read again only on that error path, to tell a bad take from a bad file.
            if (!window.openFile(file, true, takeName)) {
                const bool fileReads = bool(evo::Document::load(file));
                auto error = evo::Document::load(file, {}, takeName);
                std::fprintf(stderr, "motionevo: %s%s\n", fileReads ? "--take: " : "",
                             qUtf8Printable(error ? QStringLiteral("cannot open %1").arg(file) : error.error().toString()));
                return fileReads ? 2 : 1;
            }
        } else if (!window.openFile(file, shooting) && shooting) {
            std::fprintf(stderr, "motionevo: cannot open %s\n", qUtf8Printable(file));
            return 1;
        }
    }
    window.setView(viewName == QLatin1String("population") || benching ? evo::MainWindow::View::Population
                                                                        : evo::MainWindow::View::Editor);
    window.show();

    if (benching) {
        evo::PopulationView* population = window.populationView();
        evo::TileView* scene = population->tiles();
        if (!population->session()) {
            std::fprintf(stderr, "motionevo: --bench-render: this project cannot be evolved\n");
            return 1;
        }
        // Plays for one second to warm up (shaders, buffers), then counts the frames the grid draws.
        auto measure = [&window, scene, benchSeconds] {
            window.playback()->play();
            QTimer::singleShot(1000, &window, [scene, benchSeconds] {
                const qint64 start = scene->framesDrawn();
                auto* clock = new QElapsedTimer;
                clock->start();
                QTimer::singleShot(int(benchSeconds * 1000.0), scene, [scene, start, clock] {
                    const double seconds = double(clock->nsecsElapsed()) * 1e-9;
                    delete clock;
                    const qint64 frames = scene->framesDrawn() - start;
                    std::printf("{\"fps\": %.1f, \"characters\": %d, \"frames\": %lld}\n", double(frames) / seconds,
                                scene->tileCount(), static_cast<long long>(frames));
                    std::fflush(stdout);
                    QApplication::exit(0);
                });
            });
        };
        whenPopulated(window, measure);
        return app.exec();
    }

    if (shooting) {
        const QString out = parser.value(screenshot);
        auto capture = [&window, out] {
            QTimer::singleShot(300, &window, [&window, out] {
                window.captureWindow([out](QImage image) {
                    const bool saved = image.save(out);
                    if (!saved)
                        std::fprintf(stderr, "motionevo: cannot write %s\n", qUtf8Printable(out));
                    QApplication::exit(saved ? 0 : 1);
                });
            });
        };
        // A population view is worth a picture with a population in it: breed the first.
        if (window.view() == evo::MainWindow::View::Population)
            whenPopulated(window, capture);
        else
            capture();
        QTimer::singleShot(30000, &app, [] {
            std::fprintf(stderr, "motionevo: the view did not render within 30 s; no screenshot\n");
            QApplication::exit(1);
        });
    }
    return app.exec();
}
