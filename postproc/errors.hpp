#pragma once
// Bad input to the post-processor: a file that is not a readable run of the expected kind,
// a missing dataset, a malformed stored scene, a bad option. pendular-post exits with
// status 2 for these (and for the HDF5 reader's errors, h5::Error), 1 for anything else.
// Messages name the file, the dataset or key, and what is wrong.
#include <stdexcept>
#include <string>

namespace pendular::post {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

} // namespace pendular::post
