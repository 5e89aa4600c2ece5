// The result-store reader: any file opens as a store (its plan, trials, artifacts and
// confirmations readable, its plan valid) or gives a StoreError (which HDF5's failures are too)
// or the stored plan's ValidationError.

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "expected.hpp"
#include "ptdoe/doe/analysis_input.hpp"
#include "ptdoe/doe/result_store.hpp"
#include "ptdoe/sim/h5.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file = std::filesystem::temp_directory_path() / ("ptdoe_fuzz_store_" + std::to_string(getpid()) + ".h5");
  if (std::FILE* out = std::fopen(file.c_str(), "wb")) {
    std::fwrite(data, 1, size, out);
    std::fclose(out);
  }
  try {
    const ptdoe::doe::ResultStore store = ptdoe::doe::ResultStore::open(file);
    for (const auto& [number, record] : store.trials()) store.artifact(number, "height_map");
    store.confirmations();
    const ptdoe::doe::Plan plan = ptdoe::doe::stored_plan(store);
    ptdoe::doe::analysis_input(plan, store);
  } catch (const ptdoe::doe::StoreError&) {  // the HDF5 layer's errors too (the same type)
  } catch (const ptdoe::sim::ValidationError&) {
  } catch (const std::exception& error) {
    ptdoe::fuzz::unexpected(error);
  }
  return 0;
}
