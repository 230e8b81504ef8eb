// follicle: the styling app. Paint placement, colour and comb maps on the model; hair follows.
#include "MainWindow.h"
#include "Timeline.h"

#include "hair/core/Error.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>

#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv)
{
  QElapsedTimer sinceStart;
  sinceStart.start();
  // Before the QApplication: the widget needs its OpenGL format as the default.
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY"))
  {
    std::cerr << "follicle: no display; run under xvfb-run -a -s \"-screen 0 1280x1024x24\" "
                 "(for example with --screenshot out.png)\n";
    return 1;
  }
  // Qt takes -style/--style for its widget style; Follicle's --style names a hair style. Qt gets
  // the arguments without it, the parser below reads them all.
  QStringList arguments;
  std::vector<char*> qtArguments;
  for (int i = 0; i < argc; ++i)
  {
    arguments << QString::fromLocal8Bit(argv[i]);
    const std::string a = argv[i];
    if (a == "--style" || a == "-style")
    {
      if (i + 1 < argc)
      {
        arguments << QString::fromLocal8Bit(argv[++i]);
      }
      continue;
    }
    if (a.rfind("--style=", 0) == 0 || a.rfind("-style=", 0) == 0)
    {
      continue;
    }
    qtArguments.push_back(argv[i]);
  }
  int qtArgc = static_cast<int>(qtArguments.size());
  qtArguments.push_back(nullptr);
  QApplication app(qtArgc, qtArguments.data());
  QApplication::setApplicationName("Follicle");
  QApplication::setOrganizationName("Follicle");
  QApplication::setApplicationVersion("0.1.0");

  QCommandLineParser parser;
  parser.setApplicationDescription("Style hair by painting texture maps on a 3D model.");
  parser.addHelpOption();
  parser.addVersionOption();
  const QCommandLineOption meshOption(
    "mesh", "Mesh to open (OBJ, PLY, STL, OFF, VTP).", "file", FOLLICLE_DEFAULT_MESH);
  const QCommandLineOption surfaceOption(
    "surface", "Parametric surface instead of a mesh: sphere, ellipsoid, cylinder, torus.", "name");
  const QCommandLineOption volumeOption(
    "volume", "Grow on an isosurface of this scalar volume (.vti, .mha, .vts).", "file");
  const QCommandLineOption isoOption("iso", "The isovalue for --volume.", "value", "0");
  const QCommandLineOption styleOption(
    "style", "Style to open (style.json).", "file", FOLLICLE_DEFAULT_STYLE);
  const QCommandLineOption newStyleOption("new-style", "Start with an empty style.");
  const QCommandLineOption screenshotOption(
    "screenshot", "Open, render, save the main window's image to FILE and exit.", "file");
  const QCommandLineOption sizeOption("size", "Window size WxH.", "WxH", "1280x860");
  const QCommandLineOption recoveryOption(
    "recovery-dir", "Folder of the autosave and crash recovery files.", "dir");
  const QCommandLineOption recoverOption("recover", "Recover an autosaved session without asking.");
  const QCommandLineOption threadsOption("threads", "Growth threads (0: all cores).", "n", "0");
  const QCommandLineOption framesOption("frames",
    "An animation of --mesh: frame files of its topology (a glob, \"talk/frame_*.off\", sorted "
    "by name, or a .pvd time series), shown on a timeline; painting edits the rest pose.",
    "pattern");
  const QCommandLineOption frameOption("frame",
    "With --frames: the frame shown at start (0 is the first; default the rest pose).",
    "n");
  const QCommandLineOption playOption("play", "With --frames: start playing.");
  const QCommandLineOption traceOption("frame-trace",
    "Write every frame shown (time, input-to-screen ms, preview, points) and camera, wheel and "
    "stroke event to this CSV file, for measuring.",
    "file");
  parser.addOptions({ meshOption,
    surfaceOption,
    volumeOption,
    isoOption,
    styleOption,
    newStyleOption,
    screenshotOption,
    sizeOption,
    recoveryOption,
    recoverOption,
    threadsOption,
    framesOption,
    frameOption,
    playOption,
    traceOption });
  parser.process(arguments);

  const bool screenshot = parser.isSet(screenshotOption);
  follicle::gui::WindowOptions options;
  options.recoveryDir = parser.value(recoveryOption);
  options.askToRecover = !parser.isSet(recoverOption);
  options.noRecovery = screenshot;
  options.threads = parser.value(threadsOption).toInt();
  std::ofstream trace; // outlives the window, which writes to it
  follicle::gui::MainWindow window(options);
  window.setQuiet(screenshot);
  window.setShowTimings(!screenshot);
  const QStringList size = parser.value(sizeOption).split('x');
  if (size.size() == 2 && size[0].toInt() > 0 && size[1].toInt() > 0)
  {
    window.resize(size[0].toInt(), size[1].toInt());
  }
  if (parser.isSet(traceOption))
  {
    trace.open(parser.value(traceOption).toStdString());
    if (!trace)
    {
      std::cerr << "follicle: cannot write the frame trace "
                << parser.value(traceOption).toStdString() << '\n';
      return 1;
    }
    trace << std::unitbuf << std::fixed << std::setprecision(2)
          << "event,ms,value,preview,points\n";
    window.view()->setTrace(&trace);
  }
  window.show();

  follicle::LoadRequest request;
  if (parser.isSet(volumeOption))
  {
    request.volume = parser.value(volumeOption).toStdString();
    request.iso = parser.value(isoOption).toFloat();
  }
  else if (parser.isSet(surfaceOption))
  {
    request.surface = parser.value(surfaceOption).toStdString();
  }
  else
  {
    request.mesh = parser.value(meshOption).toStdString();
  }
  if (!parser.isSet(newStyleOption))
  {
    request.style = parser.value(styleOption).toStdString();
  }

  // The animation, once the mesh is open: its frame shown, playing if asked.
  const auto animate = [&parser, &window, &framesOption, &frameOption, &playOption]
  {
    if (!parser.isSet(framesOption))
    {
      return true;
    }
    if (!window.loadAnimation(parser.value(framesOption)))
    {
      return false;
    }
    if (parser.isSet(frameOption))
    {
      window.showFrame(parser.value(frameOption).toInt());
    }
    if (parser.isSet(playOption))
    {
      window.timeline()->setPlaying(true);
    }
    return true;
  };
  if (screenshot)
  {
    if (!window.openAndWait(request) || !animate())
    {
      return 1; // the window has written why to stderr
    }
    window.view()->renderNow();
    std::cerr << "follicle: first full frame after " << sinceStart.elapsed() << " ms\n";
    if (!window.saveScreenshot(parser.value(screenshotOption)))
    {
      return 1;
    }
    std::cout << "follicle: wrote " << parser.value(screenshotOption).toStdString() << '\n';
    return 0;
  }
  // Recovery first: if the last session crashed, its autosave replaces the default files. A
  // start-up mesh or style that cannot be opened ends the app with status 1 once its message
  // has been answered (a cancelled load leaves the window open).
  QTimer::singleShot(0,
    &window,
    [&window, request, animate]
    {
      if (!window.offerRecovery())
      {
        window.open(request,
          [animate](follicle::LoadStatus status)
          {
            if (status == follicle::LoadStatus::Failed ||
              (status == follicle::LoadStatus::Loaded && !animate()))
            {
              QApplication::exit(1);
            }
          });
      }
    });
  return QApplication::exec();
}
