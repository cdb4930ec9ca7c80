// Reuse a superelement file only when nothing that made it has changed: the file's stored
// input hash is compared with the present inputs'; a stale file is rebuilt and replaced, a
// corrupt one stops the run (it is neither reused nor overwritten, so nothing is lost that a
// person may want to inspect).
#pragma once

#include <seiche/io/superelement_data.h>
#include <seiche/reduction/input_hash.h>

#include <filesystem>
#include <functional>

namespace seiche::reduction
{
  struct CachedSuperelement
  {
    io::SuperelementData data;
    bool                 reused = false; ///< read from the file instead of built
  };

  /// Read `path` when it exists and its hash equals `inputs.hex()`; otherwise call `build`,
  /// write its result to `path` (atomically) and return it. Throws (from the reader) when an
  /// existing file is corrupt or truncated.
  CachedSuperelement load_or_build_superelement(const std::filesystem::path &path,
                                                const InputHash             &inputs,
                                                const std::function<io::SuperelementData()> &build);
} // namespace seiche::reduction
