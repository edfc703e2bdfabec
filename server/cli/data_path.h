// Input files named on the command line, found as the user's or as shipped ones.
#pragma once

#include <CLI/CLI.hpp>

namespace locomod::cli {

/// A CLI11 validator (for ->transform()) of a job, plan or campaign file: the path as given when
/// it exists, else the same relative path under the data search path (core/home.h), so that
/// `locomod train jobs/morf/base.json` runs the shipped job from any folder. Fails naming the
/// folders searched.
CLI::Validator data_file();

}  // namespace locomod::cli
