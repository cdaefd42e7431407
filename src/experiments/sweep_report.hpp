#pragma once
// Figures and summary of a sweep, from its run directories: per setting (and e0 scale) and seed, the final
// training return, e* in inference, the final position error, the torque's total variation, depletions and
// energy spent in training. With --e0-scale: return and e*(φ_e0) against e0/e*(φ∞), seeds as min–max bands,
// φ∞ as reference lines — the energy–performance front.
#include <filesystem>

namespace etank::experiments {

// Writes figures/*.png (with --e0-scale), summary.json and summary.md (atomically).
void write_sweep_report(const std::filesystem::path& study_dir);

}  // namespace etank::experiments
