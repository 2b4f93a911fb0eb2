// The one Catch2 main shared by every rung executable (compiled once).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
