# Widget tests drive the real widgets; they need a display (scripts/test runs ctest
# under xvfb-run) because QOpenGLWidget does not work on the offscreen platform.
stampforge_add_test(tst_viewport
  SOURCES tst_viewport.cpp ViewportFixtures.cpp
  LIBS stampforge_widgets
  LABEL widgets)
stampforge_add_test(tst_viewport_overlays
  SOURCES tst_viewport_overlays.cpp ViewportFixtures.cpp
  LIBS stampforge_widgets
  LABEL widgets)
stampforge_add_test(tst_fieldguard
  SOURCES tst_fieldguard.cpp
  LIBS stampforge_widgets
  LABEL widgets)
