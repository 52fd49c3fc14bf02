# The presenter builder: from a photo session to an image base. dlib is linked here and nowhere
# else, and included in src/dlib_landmarks.cpp only (a slow, memory-hungry translation unit).
add_library(rosto_photo_builder STATIC src/dlib_landmarks.cpp src/face_pose.cpp src/face_proportions.cpp
                                       src/capture_guide.cpp src/registration.cpp src/session.cpp
                                       src/base_builder.cpp src/build_steps.cpp src/build_report.cpp src/build_output.cpp
                                       src/face_geometry.cpp src/movement_check.cpp src/portrait.cpp src/portrait_geometry.cpp
                                       src/portrait_mouth.cpp src/one_photo_truth.cpp src/portrait_review.cpp src/photo_ops.cpp src/html.cpp)
target_include_directories(rosto_photo_builder PUBLIC include)
# Debian's dlib-1.pc lists BLAS and LAPACK as file paths, which CMake would put before the
# objects that need them; the libraries are named here instead.
find_library(DLIB_LIBRARY dlib REQUIRED)
find_package(BLAS REQUIRED)
find_package(LAPACK REQUIRED)
find_package(Threads REQUIRED)
target_link_libraries(rosto_photo_builder PUBLIC rosto_synth
                      PRIVATE rosto_warnings rosto_ui rosto_presenter ${DLIB_LIBRARY} LAPACK::LAPACK BLAS::BLAS
                              Threads::Threads)
