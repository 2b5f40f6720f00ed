# openfab_target_defaults(target): warnings and include root shared by all of
# our own targets. Third-party headers are included as SYSTEM by their
# imported targets, so the warnings only concern our code.
function(openfab_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-unused-parameter)
  target_include_directories(${target} PUBLIC "${PROJECT_SOURCE_DIR}")
endfunction()
