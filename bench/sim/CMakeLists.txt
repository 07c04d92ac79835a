add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE fsnav_sim_bridge fsnav_common benchmark::benchmark fsnav_warnings
  OpenCV::core OpenCV::imgproc OpenCV::imgcodecs)  # the JPEG baseline (BM_JpegOpenCv)
