# Tests of the shared FMI layer (fmus/common) and of FMU packaging, driving AcsDecay.so through dlopen.
add_subdirectory(units)
