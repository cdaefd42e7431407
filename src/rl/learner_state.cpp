#include "rl/learner_state.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <torch/torch.h>

#include <vector>

#include "io/error.hpp"

namespace etank::rl {

std::string shape_text(const torch::Tensor& tensor) {
  std::vector<std::int64_t> sizes(tensor.sizes().begin(), tensor.sizes().end());
  return fmt::format("[{}]", fmt::join(sizes, ", "));
}

const torch::Tensor& checked_entry(const std::map<std::string, torch::Tensor>& state, const std::string& name,
                                   const torch::Tensor& like) {
  const auto found = state.find(name);
  if (found == state.end()) throw UserError(fmt::format("checkpoint: missing entry '{}'", name));
  if (found->second.sizes() != like.sizes() || found->second.scalar_type() != like.scalar_type())
    throw UserError(fmt::format("checkpoint: entry '{}' has shape {} but this configuration needs {}", name,
                                shape_text(found->second), shape_text(like)));
  // A malformed archive can declare a tensor larger than its storage: copying it read address 0 (SEGV,
  // found by the checkpoint mutations). Saved tensors are contiguous clones, so require that, in bounds.
  const torch::Tensor& tensor = found->second;
  const bool backed = tensor.numel() == 0 ||
                      (tensor.is_contiguous() && tensor.storage().data() != nullptr &&
                       static_cast<std::size_t>(tensor.storage_offset() + tensor.numel()) * tensor.element_size() <=
                           tensor.storage().nbytes());
  if (!backed) throw UserError(fmt::format("checkpoint: entry '{}' is not backed by its stored data", name));
  // Training refuses to save non-finite values, so a NaN here was made elsewhere: do not resume from it.
  if (tensor.is_floating_point() && !torch::isfinite(tensor).all().item<bool>())
    throw UserError(fmt::format("checkpoint: entry '{}' holds non-finite values", name));
  return tensor;
}

}  // namespace etank::rl
