# HDF5 output layer: the RAII/checked layer over the HDF5 C API (h5.hpp) and
# the sweep file writer (sweep_file.hpp). H5DS* (dimension scales) live in
# the high-level library, which FindHDF5 exposes as hdf5::hdf5_hl only
# (HDF5::HDF5 holds the C library alone).
tailsweep_layer(outputs
  SOURCES src/h5.cpp src/chunk_codec.cpp src/sweep_file.cpp src/designs.cpp src/static_group.cpp
          src/trajectories.cpp src/transition_groups.cpp src/comparison_group.cpp src/provenance.cpp
          src/file_info.cpp src/schema.cpp
  DEPS tailsweep::engine HDF5::HDF5 hdf5::hdf5_hl TBB::tbb ZLIB::ZLIB)
