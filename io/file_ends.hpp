#pragma once

#include <cstddef>
#include <string>

namespace bijam {

// The first or last `bytes` bytes of a file (fewer where it is shorter; empty where it cannot be
// read): enough to recognise a file by its signature or closing mark without reading it whole.
std::string head_of(const std::string& path, std::size_t bytes);
std::string tail_of(const std::string& path, std::size_t bytes);

} // namespace bijam
