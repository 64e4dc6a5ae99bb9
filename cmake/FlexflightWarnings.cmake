include_guard(GLOBAL)
option(FF_WERROR "Treat warnings as errors" ON)
# The ASan + UBSan build of `scripts/setup.sh sanitize` (its own build folder).
option(FF_SANITIZE "Build with -fsanitize=address,undefined (scripts/setup.sh sanitize)" OFF)

# ff_target_warnings(<target>): the project's warning set, as errors.
function(ff_target_warnings target)
  get_target_property(type ${target} TYPE)
  set(scope PRIVATE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    return()
  endif()
  target_compile_options(${target} ${scope}
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
      -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wconversion
      -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough
      # GCC 12 reports false -Wrestrict/-Wstringop-overflow inside libstdc++'s
      # std::string and std::vector code at -O2 (GCC bugs 105329, 106199).
      $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict -Wno-stringop-overflow>
      # Only under the sanitizers GCC 12 warns falsely of maybe-uninitialized
      # members inside <regex> (std::__detail::_Executor).
      $<$<AND:$<CXX_COMPILER_ID:GNU>,$<BOOL:${FF_SANITIZE}>>:-Wno-maybe-uninitialized>>
    $<$<COMPILE_LANGUAGE:C>:-Wall -Wextra -Wpedantic>)
  if(FF_WERROR)
    target_compile_options(${target} ${scope} -Werror)
  endif()
endfunction()
