# The kiosk on a real X server (Xvfb) rather than SDL's offscreen driver: SDL's x11 video driver,
# a full-screen window, the renderer the server offers. Runs a few seconds of the demo with
# ALSA's null device, then checks the figures line and the screenshot it saved.
set(work "${WORK_DIR}")
file(REMOVE_RECURSE "${work}")
file(MAKE_DIRECTORY "${work}")
file(WRITE "${work}/null.conf" "pcm.!default { type null }\nctl.!default { type hw card 0 }\n")
set(ENV{ALSA_CONFIG_PATH} "/usr/share/alsa/alsa.conf:${work}/null.conf")
unset(ENV{SDL_VIDEODRIVER})
execute_process(
  COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" ${ROSTO} kiosk --script ${SCRIPT} --demo
          --run-for 6 --screenshot ${work}/xvfb.png --stats
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "exit status ${status}\nstdout: ${out}\nstderr: ${err}")
endif()
if(NOT out MATCHES "kiosk stats: frames=([0-9]+) ")
  message(FATAL_ERROR "no stats line:\n${out}")
endif()
if(CMAKE_MATCH_1 LESS 100)
  message(FATAL_ERROR "only ${CMAKE_MATCH_1} frames in 6 s:\n${out}")
endif()
if(NOT EXISTS "${work}/xvfb.png")
  message(FATAL_ERROR "no screenshot")
endif()
file(READ "${work}/xvfb.png" header LIMIT 24 HEX)
# PNG signature, then the IHDR chunk: width and height as big-endian 32-bit numbers
string(SUBSTRING "${header}" 32 16 size)
if(NOT size STREQUAL "0000050000000400")
  message(FATAL_ERROR "the screenshot is not 1280x1024 (full screen): ${size}")
endif()
message(STATUS "${out}")
