# rpc_interp: time-parameterised interpolation curves (value + 1st + 2nd derivative).
add_library(rpc_interp
  src/cosine_interpolate.cpp
  src/hermite_curve.cpp
  src/min_jerk_curve.cpp
  src/hermite_quaternion_curve.cpp)
target_include_directories(rpc_interp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rpc_interp PUBLIC Eigen3::Eigen)
