// Rows of text in columns aligned under their headings, two spaces apart, as the listing
// commands print them.
#pragma once

#include <string>
#include <vector>

namespace saycan::cli {

std::string aligned_columns(const std::vector<std::string>& headings,
                            const std::vector<std::vector<std::string>>& rows);

}  // namespace saycan::cli
