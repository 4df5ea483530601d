# The typed IR and its passes. Eigen: the expression interpreter's values
# and Jacobians (ir/passes/expression_program.h).
zebc_stage(zebc_ir ir zebc_frontend Eigen3::Eigen)

# The expression interpreter runs in the solver's inner loop: -O3 as the
# backend's (no -ffast-math, no -march: the same floating-point operations).
if(NOT ZEBC_SANITIZE)
  set_source_files_properties(${PROJECT_SOURCE_DIR}/ir/passes/expression_interpreter.cpp
                              PROPERTIES COMPILE_OPTIONS $<$<CONFIG:RelWithDebInfo,Release>:-O3>)
endif()
