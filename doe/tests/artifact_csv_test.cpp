// `doe sim --artifacts`: the layout of each kind of artifact as CSV (a table, a map on a grid, a
// bare array), each value written so that it reads back to the same double.

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "ptdoe/doe/commands.hpp"

namespace {

using ptdoe::sim::Artifact;

// The drum's angle history: column names with their units; 0.1 + 0.2 (not 0.3 in binary) is
// written with enough digits to read back exactly.
TEST(ArtifactCsv, ATableKeepsItsColumnsAndEveryBit) {
  Artifact table;
  table.name = "surface_angle";
  table.shape = {2, 3};
  table.values = {0.0, 0.0, 0.1 + 0.2, 1e-3, 0.5, -0.25};
  table.unit = "s, rad, rad";
  table.column_names = {"time", "drum_angle", "surface_angle"};
  table.column_units = {"s", "rad", "rad"};
  std::ostringstream out;
  ptdoe::doe::write_artifact_csv(table, out);
  EXPECT_EQ(out.str(), "time [s],drum_angle [rad],surface_angle [rad]\n0,0,0.30000000000000004\n0.001,0.5,-0.25\n");
  EXPECT_EQ(std::stod("0.30000000000000004"), 0.1 + 0.2);
}

// A height map of 2 x 3 cells 2 um apart: the first row holds the columns' x, the first column
// the rows' y, in metres. A transposed map (x down the rows) would put 3 numbers in the header.
TEST(ArtifactCsv, AMapCarriesItsAxes) {
  Artifact map;
  map.name = "height_map";
  map.shape = {2, 3};
  map.values = {1, 2, 3, 4, 5, 6};
  map.unit = "m";
  map.grid_step = 2e-6;
  std::ostringstream out;
  ptdoe::doe::write_artifact_csv(map, out);
  EXPECT_EQ(out.str(), "y/x [m],0,2e-06,4e-06\n0,1,2,3\n2e-06,4,5,6\n");
}

// An array without names: numbered columns in its unit, one line a row of its first dimension.
TEST(ArtifactCsv, AnUnnamedArrayIsNumbered) {
  Artifact bare;
  bare.name = "weights";
  bare.shape = {3};
  bare.values = {7, 8, 9};
  bare.unit = "kg";
  std::ostringstream out;
  ptdoe::doe::write_artifact_csv(bare, out);
  EXPECT_EQ(out.str(), "value_1 [kg]\n7\n8\n9\n");
}

}  // namespace
