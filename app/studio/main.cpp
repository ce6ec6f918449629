// seaway-studio: the Qt 6 studio. `seaway-studio [--lang de] [CASE.yaml]`; --version and
// --help need no display.

#include <QApplication>
#include <QElapsedTimer>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QTimer>
#include <QTranslator>
#include <clocale>
#include <cstdio>
#include <cstring>
#include <string>

#include "main_window.h"
#include "scene_view.h"
#include "seaway/version.h"

namespace {

const char* kUsage =
    "usage: seaway-studio [--lang LANG] [--screenshot FILE] [CASE.yaml]\n"
    "       seaway-studio --version | --help\n"
    "\n"
    "The Seaway studio: case tree and property editor, runs with live plots, 3D playback.\n"
    "--lang LANG        the language of the interface (de, en); default: the 'language'\n"
    "                   setting, else the system locale\n"
    "--screenshot FILE  opens the case, waits for its 3D view, saves a picture of the window\n"
    "                   (PNG) and quits (exit status 1 when the view stays empty for 60 s)\n";

}  // namespace

int main(int argc, char** argv) {
  // Answers that need no display come first.
  std::string lang;
  std::string casePath;
  std::string screenshot;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--version") == 0 || std::strcmp(argv[i], "-V") == 0) {
      std::printf("seaway-studio %s\n", seaway::kVersion);
      return 0;
    }
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (std::strcmp(argv[i], "--lang") == 0 && i + 1 < argc) {
      lang = argv[++i];
    } else if (std::strcmp(argv[i], "--screenshot") == 0 && i + 1 < argc) {
      screenshot = argv[++i];
    } else if (argv[i][0] != '-') {
      casePath = argv[i];
    }
  }

  seaway::studio::SceneView::setDefaultSurfaceFormat();

  QApplication app(argc, argv);
  // QApplication set the C locale from the environment; the core reads and writes numbers
  // with the C library (case files, records, WAMIT files), which must keep the point as the
  // decimal separator whatever the user's locale (a German desktop would write 1,5).
  std::setlocale(LC_NUMERIC, "C");
  QApplication::setOrganizationName(QStringLiteral("Seaway"));
  QApplication::setApplicationName(QStringLiteral("seaway-studio"));
  QApplication::setApplicationVersion(QString::fromLatin1(seaway::kVersion));

  // The interface language: --lang, the setting, else the system locale.
  QString language = QString::fromStdString(lang);
  if (language.isEmpty())
    language = QSettings().value(QStringLiteral("language")).toString();
  const QLocale locale = language.isEmpty() ? QLocale::system() : QLocale(language);
  // The language in use, for Help > Language to tick (--lang is not the saved setting).
  qApp->setProperty("seaway.language", QString::fromStdString(lang));
  QTranslator translator;
  if (translator.load(locale, QStringLiteral("seaway"), QStringLiteral("_"),
                      QStringLiteral(":/i18n")))
    QApplication::installTranslator(&translator);
  QTranslator qtTranslator;
  if (qtTranslator.load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                        QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
    QApplication::installTranslator(&qtTranslator);

  seaway::studio::MainWindow window;
  // With --screenshot nobody is there to answer a dialog: a case that cannot be opened is an
  // error on stderr and exit status 2 (the window opened it before showing itself).
  if (!screenshot.empty() && !casePath.empty()) {
    QString error;
    if (!window.openCase(QString::fromStdString(casePath), &error)) {
      std::fprintf(stderr, "seaway-studio: %s\n", error.toUtf8().constData());
      return 2;
    }
  }
  window.show();
  if (screenshot.empty() && !casePath.empty())
    window.openCase(QString::fromStdString(casePath));
  if (!screenshot.empty()) {
    // Waits for the 3D view's first picture, then saves the window and quits.
    auto* poll = new QTimer(&window);
    QElapsedTimer clock;
    clock.start();
    QObject::connect(poll, &QTimer::timeout, &window, [&window, &clock, screenshot, poll] {
      if (window.sceneView()->hasScene() && clock.elapsed() > 1000) {
        poll->stop();
        QTimer::singleShot(500, &window, [&window, screenshot] {
          const QString path = QString::fromStdString(screenshot);
          const bool ok = window.grab().save(path);
          std::printf("seaway-studio: %s %s (%s)\n", ok ? "wrote" : "cannot write",
                      screenshot.c_str(), window.statusText().toUtf8().constData());
          window.document()->undoStack()->setClean();
          QApplication::exit(ok ? 0 : 1);
        });
      } else if (clock.elapsed() > 60000) {
        std::printf("seaway-studio: the 3D view stayed empty\n");
        QApplication::exit(1);
      }
    });
    poll->start(100);
  }
  return QApplication::exec();
}
