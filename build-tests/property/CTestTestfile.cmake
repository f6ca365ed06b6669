# CMake generated Testfile for 
# Source directory: /work/main/property
# Build directory: /work/main/build-tests/property
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
