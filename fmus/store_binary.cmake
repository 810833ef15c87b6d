# cmake -DZIPTOOL=... -DARCHIVE=... -DENTRY=... -P store_binary.cmake
# Stores one entry of a zip archive uncompressed (method 0, which FMI 2.0 allows beside deflate):
# the FMU's shared library, which the importer extracts at every load; inflating the four
# libraries of the MTR 122 was ~10 ms of the 0.2 s `mowersim modes` (docs/fmus.md).
execute_process(COMMAND ${ZIPTOOL} ${ARCHIVE} name_locate ${ENTRY} 0
  OUTPUT_VARIABLE located RESULT_VARIABLE status)
string(REGEX MATCH "found at index ([0-9]+)" found "${located}")
if(NOT status EQUAL 0 OR NOT found)
  message(FATAL_ERROR "store_binary: ${ENTRY} not found in ${ARCHIVE}: ${located}")
endif()
execute_process(COMMAND ${ZIPTOOL} ${ARCHIVE} set_file_compression ${CMAKE_MATCH_1} store 0
  RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "store_binary: ziptool could not store ${ENTRY} in ${ARCHIVE}")
endif()
