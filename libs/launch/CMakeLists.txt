# Starting the stack's services as supervised child processes: fsnav-launch's and fsnav-eval's.
add_library(fsnav_launch STATIC src/launcher.cpp)
target_include_directories(fsnav_launch PUBLIC include)
target_link_libraries(fsnav_launch PUBLIC fsnav_common PRIVATE fsnav_warnings)
