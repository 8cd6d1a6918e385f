# cmake -DREADME=<README.md> -DEXAMPLE=<examples/MinimalPlan.cpp> -P CheckReadmeExample.cmake
#
# Fails unless the first ```cpp block of the README's "## Using cmgp from C++" section is the
# example file, byte for byte: the smallest program the README shows is the one ctest builds and runs.

# Sets `out` to what follows the first `marker` in `text`; fails with `missing` when there is none.
function(text_after text marker missing out)
  string(FIND "${text}" "${marker}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${README}: ${missing}")
  endif()
  string(LENGTH "${marker}" length)
  math(EXPR at "${at} + ${length}")
  string(SUBSTRING "${text}" ${at} -1 rest)
  set(${out} "${rest}" PARENT_SCOPE)
endfunction()

file(READ "${README}" readme)
file(READ "${EXAMPLE}" example)
text_after("${readme}" "\n## Using cmgp from C++\n" "no \"## Using cmgp from C++\" section" section)
text_after("${section}" "\n```cpp\n" "the \"Using cmgp from C++\" section has no ```cpp block" code)
string(FIND "${code}" "\n```" close)
if(close EQUAL -1)
  message(FATAL_ERROR "${README}: the ```cpp block of \"Using cmgp from C++\" is not closed")
endif()
math(EXPR length "${close} + 1")
string(SUBSTRING "${code}" 0 ${length} block)
if(NOT block STREQUAL example)
  message(FATAL_ERROR "${README}: the ```cpp block of \"Using cmgp from C++\" differs from ${EXAMPLE}; "
                      "copy the example file into the README verbatim")
endif()
message(STATUS "the README's C++ example is ${EXAMPLE}")
