#include <seiche/io/superelement_file.h>
#include <seiche/reduction/superelement_cache.h>

namespace seiche::reduction
{
  CachedSuperelement load_or_build_superelement(const std::filesystem::path &path,
                                                const InputHash             &inputs,
                                                const std::function<io::SuperelementData()> &build)
  {
    const std::string hash = inputs.hex();
    if (std::filesystem::exists(path) && io::read_superelement_hash(path) == hash)
      return {io::read_superelement_file(path), true};
    CachedSuperelement result{build(), false};
    result.data.input_hash = hash;
    result.data.parameters = inputs.inputs();
    io::write_superelement_file(path, result.data);
    return result;
  }
} // namespace seiche::reduction
