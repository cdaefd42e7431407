#pragma once
// Reading a learner's checkpoint tensors, shared by both learners (they read and write the same entries).
#include <torch/types.h>

#include <map>
#include <string>

namespace etank::rl {

// "[2, 4, 256]"
std::string shape_text(const torch::Tensor& tensor);

// The entry `name` of a loaded learner state, checked as a resume needs it: present, of the shape and type
// of `like`, backed by its stored data (a forged archive can declare more than it holds) and finite. Throws
// UserError naming the entry.
const torch::Tensor& checked_entry(const std::map<std::string, torch::Tensor>& state, const std::string& name,
                                   const torch::Tensor& like);

}  // namespace etank::rl
