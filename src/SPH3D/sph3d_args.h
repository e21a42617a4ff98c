/* SPH3D: reading the styles' arguments. A keyword whose value is one of a few words: the index of
   the word, or a LAMMPS error naming the style, the keyword, the words and what was given. */

#ifndef LMP_SPH3D_ARGS_H
#define LMP_SPH3D_ARGS_H

#include "error.h"

#include <string>
#include <vector>

namespace SPH3D {

inline int word_choice(LAMMPS_NS::Error *error, const char *style, const std::string &key, const char *value,
                       const std::vector<std::string> &words)
{
  for (size_t k = 0; k < words.size(); k++)
    if (words[k] == value) return (int) k;
  std::string list = words[0];
  for (size_t k = 1; k < words.size(); k++) list += (k + 1 == words.size() ? " or " : ", ") + words[k];
  error->all(FLERR, "{}: {} must be {}, got '{}'", style, key, list, value);
  return 0;
}

}    // namespace SPH3D

#endif
