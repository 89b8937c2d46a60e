# cmake -DCSV=segway_points.csv -DOUTPUT=points.h -P points.cmake
# The golden points as a C array (the CSV's shortest decimal texts, which every
# C compiler reads to the same doubles; inf becomes INFINITY).
file(STRINGS ${CSV} rows)
list(POP_FRONT rows header)
set(text "/* Generated from ${CSV} by tests/arm/points.cmake. */\n#include <math.h>\nstatic const double points[][5] = {\n")
foreach(row IN LISTS rows)
  string(REPLACE "-inf" "-INFINITY" row "${row}")
  string(REGEX REPLACE "(^|,)inf" "\\1INFINITY" row "${row}")
  string(APPEND text "  {${row}},\n")
endforeach()
string(APPEND text "};\n")
file(WRITE ${OUTPUT}.tmp "${text}")
file(RENAME ${OUTPUT}.tmp ${OUTPUT})
