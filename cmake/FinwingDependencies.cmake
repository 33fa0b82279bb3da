# MuJoCo comes from the pinned wheel (cmake/FinwingMujoco.cmake); every other
# dependency is a Debian package. scripts/install-deps.sh installs them all.
include(FinwingMujoco)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED)  # SHA-256 of models for provenance
