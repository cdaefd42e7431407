#pragma once
// TorchScript on both sides of a training run:
//  - export: the deterministic actor a = tanh(μ(normalise(s))) as a self-contained TorchScript module
//    (policy.pt), observation normalisation folded in, loadable by `--policy torchscript:` and by PyTorch
//    (torch.jit.load) — input float tensor [N, O] or [O], output [N, A] or [A];
//  - import: any TorchScript module mapping a float tensor of observations to actions, as a Policy.
#include <filesystem>
#include <memory>
#include <span>
#include <string>

#include "core/env.hpp"
#include "core/policy.hpp"

namespace etank::rl {

class SacAgent;

// Writes the module atomically. Throws UserError when the file cannot be written.
void export_deterministic_actor(SacAgent& agent, const std::filesystem::path& path);

// Loads FILE.pt and checks it once on a zero observation. Throws UserError when the file is missing or
// not TorchScript, when forward fails on a [1, O] float tensor, or when its output size differs from the
// environment's action size.
std::unique_ptr<core::Policy> load_torchscript_policy(const std::filesystem::path& path, const core::EnvSpec& env);

}  // namespace etank::rl
