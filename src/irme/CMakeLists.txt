# One library per concern; dependencies run one way:
#   core <- io <- report
#   core <- materials <- response (the interface reader)
#   materials <- identify ; response + materials + io + climate + engine <- simulate
#   core + io <- climate
#   core + io <- traffic
irme_module(core DEPS nlohmann_json::nlohmann_json fmt::fmt)
irme_module(io DEPS irme::core)
irme_module(report DEPS irme::core irme::io)
target_compile_definitions(irme_report PRIVATE IRME_VERSION="${PROJECT_VERSION}")
irme_module(response DEPS irme::core irme::io irme::materials Eigen3::Eigen)
# The files of vector lanes (core/lanes.hpp: the response engine, fast_math, largest_eigenvalue,
# bracket_strains): their helpers
# pass vectors of doubles by value, inlined within the file, so GCC's note that this ABI differs
# with and without AVX does not apply; no multiply-add is fused (-ffp-contract=off), so that
# their AVX-512 clones (which have FMA) round as the scalar code does.
set_source_files_properties(response/kernel.cpp response/layered_elastic.cpp core/fast_math.cpp engine/bracket_strains.cpp PROPERTIES COMPILE_OPTIONS "-Wno-psabi;-ffp-contract=off")
# Its square roots only ever see arguments >= 0: without errno they vectorise.
set_source_files_properties(engine/largest_eigenvalue.cpp PROPERTIES COMPILE_OPTIONS "-Wno-psabi;-ffp-contract=off;-fno-math-errno")
irme_module(materials DEPS irme::core irme::io)
irme_module(identify DEPS irme::materials irme::io irme::report Ceres::ceres Eigen3::Eigen)
irme_module(climate DEPS irme::core irme::io Eigen3::Eigen)
irme_module(simulate DEPS irme::response irme::materials irme::io irme::report irme::identify irme::climate irme::engine)
irme_module(traffic DEPS irme::core irme::io)
irme_module(engine DEPS irme::response irme::materials irme::io Eigen3::Eigen)
irme_module(design DEPS irme::engine irme::simulate irme::traffic irme::climate irme::response irme::materials irme::io irme::report)
irme_module(reliability DEPS irme::design irme::core irme::io irme::report)

add_library(irme_all INTERFACE)
set_target_properties(irme_all PROPERTIES EXPORT_NAME irme)
target_link_libraries(irme_all INTERFACE irme::core irme::io irme::report irme::response
                      irme::materials irme::identify irme::simulate irme::climate
                      irme::traffic
                      irme::engine irme::design)
add_library(irme::irme ALIAS irme_all)
target_link_libraries(irme_all INTERFACE irme::reliability)

# Optional: irme batch on MPI ranks (target irme::batch_mpi), ON when an MPI is found (Debian:
# libopenmpi-dev). The CLI links it and calls MPI only when started by mpirun/srun.
find_package(MPI QUIET COMPONENTS CXX)
option(IRME_MPI "irme batch shares rows among MPI ranks (needs an MPI, e.g. libopenmpi-dev)" ${MPI_CXX_FOUND})
if(IRME_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  add_library(irme_batch_mpi STATIC batch_mpi/batch_mpi.cpp)
  add_library(irme::batch_mpi ALIAS irme_batch_mpi)
  target_include_directories(irme_batch_mpi PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
  target_link_libraries(irme_batch_mpi PUBLIC irme::reliability PRIVATE MPI::MPI_CXX)
  irme_warnings(irme_batch_mpi)
endif()
