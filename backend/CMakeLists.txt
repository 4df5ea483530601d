# Skeleton model, kinematics, comfort, solver, animation, emitters.
zebc_stage(zebc_backend backend zebc_ir Eigen3::Eigen)

# The solver's inner loops (forward kinematics, the descent's small dense
# algebra, the expression Jacobians) at -O3 rather than RelWithDebInfo's
# -O2: solve_bench 8 % faster, the same output bytes (no -ffast-math, no
# -march: nothing reassociates or fuses floating-point operations). The
# sanitizer tree keeps its flags.
if(NOT ZEBC_SANITIZE)
  target_compile_options(zebc_backend PRIVATE $<$<CONFIG:RelWithDebInfo,Release>:-O3>)
endif()
