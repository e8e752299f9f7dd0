# HDF5 output layer: the RAII/checked layer over the HDF5 C API (h5.hpp) and
# the sweep file writer (sweep_file.hpp). H5DS* (dimension scales) live in
# the high-level library: tailsweep::hdf5 holds both (top CMakeLists.txt).
tailsweep_layer(outputs
  SOURCES src/h5.cpp src/chunk_codec.cpp src/sweep_file.cpp src/designs.cpp src/static_group.cpp
          src/trajectories.cpp src/transition_groups.cpp src/comparison_group.cpp src/provenance.cpp
          src/file_info.cpp src/schema.cpp src/sensitivity_group.cpp
  DEPS tailsweep::engine tailsweep::hdf5 TBB::tbb ZLIB::ZLIB)
