// seaway-studio: the Qt 6 studio. `seaway-studio [--lang de] [CASE.yaml]`; --version and
// --help need no display.

#include <QApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTranslator>
#include <cstdio>
#include <cstring>
#include <string>

#include "main_window.h"
#include "seaway/version.h"

namespace {

const char* kUsage =
    "usage: seaway-studio [--lang LANG] [CASE.yaml]\n"
    "       seaway-studio --version | --help\n"
    "\n"
    "The Seaway studio: case tree and property editor, runs with live plots, 3D playback.\n"
    "--lang LANG  the language of the interface (de, en); default: the 'language' setting,\n"
    "             else the system locale\n";

}  // namespace

int main(int argc, char** argv) {
  // Answers that need no display come first.
  std::string lang;
  std::string casePath;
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
    } else if (argv[i][0] != '-') {
      casePath = argv[i];
    }
  }

  // VTK needs a 3.2 core profile with depth and stencil, set before the application.
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  format.setSamples(0);
  QSurfaceFormat::setDefaultFormat(format);

  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("Seaway"));
  QApplication::setApplicationName(QStringLiteral("seaway-studio"));
  QApplication::setApplicationVersion(QString::fromLatin1(seaway::kVersion));

  // The interface language: --lang, the setting, else the system locale.
  QString language = QString::fromStdString(lang);
  if (language.isEmpty())
    language = QSettings().value(QStringLiteral("language")).toString();
  const QLocale locale = language.isEmpty() ? QLocale::system() : QLocale(language);
  QTranslator translator;
  if (translator.load(locale, QStringLiteral("seaway"), QStringLiteral("_"),
                      QStringLiteral(":/i18n")))
    QApplication::installTranslator(&translator);
  QTranslator qtTranslator;
  if (qtTranslator.load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                        QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
    QApplication::installTranslator(&qtTranslator);

  seaway::studio::MainWindow window;
  window.show();
  if (!casePath.empty())
    window.openCase(QString::fromStdString(casePath));
  return QApplication::exec();
}
