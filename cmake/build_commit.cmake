# Run at build time (cmake -P): writes OUTPUT, a C++ source defining
# rdopt::cli::build_commit() as the source tree's short commit, with
# "+changes" when tracked files differ from it, or "unknown" outside git.
# configure_file rewrites OUTPUT only when the text changes, so a build at
# the same commit recompiles nothing.
execute_process(COMMAND git -C "${SOURCE_DIR}" rev-parse --short=7 HEAD
                OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE failed)
if(failed)
  set(commit unknown)
else()
  execute_process(COMMAND git -C "${SOURCE_DIR}" diff --quiet HEAD -- RESULT_VARIABLE changed ERROR_QUIET)
  if(changed)
    string(APPEND commit "+changes")
  endif()
endif()
set(RDOPT_BUILD_COMMIT "${commit}")
configure_file("${SOURCE_DIR}/cli/build_commit.cpp.in" "${OUTPUT}" @ONLY)
