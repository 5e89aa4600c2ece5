// The table of engine kinds a plan's `simulator:` can name.
//
// To add an engine:
//   1. give it a library under simulators/<name>/ with a function returning sim::EngineInfo
//      (kind, scene schema, responses, optional cross-parameter check, factory);
//   2. declare that function in registry.cpp next to the others and add one PTDOE_ENGINE line
//      below naming it;
//   3. link the library into ptdoe_engines in simulators/registry/CMakeLists.txt.
// The kind string is what plans write; `doe schema` lists every entry with its parameters.
//
//           function returning the EngineInfo
PTDOE_ENGINE(ptdoe::janssen::engine_info)
PTDOE_ENGINE(ptdoe::compaction_mc::engine_info)
PTDOE_ENGINE(ptdoe::dem_spreading::engine_info)
PTDOE_ENGINE(ptdoe::dem::bed_engine_info)
PTDOE_ENGINE(ptdoe::dem::repose_engine_info)
PTDOE_ENGINE(ptdoe::dem::drum_engine_info)
PTDOE_ENGINE(ptdoe::lattice::engine_info)
