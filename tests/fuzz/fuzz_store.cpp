// The result-store reader: any file opens as a store (its plan, trials, artifacts and
// confirmations readable, its plan valid) or gives a StoreError (which HDF5's failures are too)
// or the stored plan's ValidationError.

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "expected.hpp"
#include "temp_dir.hpp"
#include "ptdoe/doe/analysis_input.hpp"
#include "ptdoe/doe/result_store.hpp"
#include "ptdoe/sim/h5.hpp"

#ifdef PTDOE_LIBFUZZER
namespace {

// The version of the superblock HDF5 would read (it looks for the signature at 0, 512, 1024, ...),
// or -1 when there is none.
int superblock_version(const std::uint8_t* data, std::size_t size) {
  static const std::uint8_t signature[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
  for (std::size_t at = 0; at + 9 <= size; at = at == 0 ? 512 : 2 * at) {
    if (std::equal(signature, signature + 8, data + at)) return data[at + 8];
  }
  return -1;
}

}  // namespace
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
#ifdef PTDOE_LIBFUZZER
  // Stores are written with checksummed metadata (superblock version 2 and up). Files in the
  // older format (superblock 0 or 1: stores of earlier ptdoe versions) have none, and HDF5 1.10.8
  // itself reads a damaged one out of bounds (H5O__msg_iterate_real, found here): not ours to fix,
  // so the fuzzer keeps to the format this program writes. The replay test reads every file.
  if (const int version = superblock_version(data, size); version >= 0 && version < 2) return 0;
#endif
  // One file per process in its own folder, rewritten for every input and removed at exit.
  static const ptdoe::testing::TempDir folder("ptdoe_fuzz_store");
  static const std::filesystem::path file = folder / "store.h5";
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
