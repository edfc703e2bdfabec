// The ids the job server gives its work, one form per kind, so that a job's id never names an
// evaluation or a campaign: "job-", "eval-" or "campaign-" and 16 lowercase hex digits.
#pragma once

#include <string>

namespace locomod {

enum class IdKind { job, eval, campaign };

/// "job", "evaluation" or "campaign": what messages call work of the kind.
const char* id_kind_name(IdKind kind);
/// What the kind's ids begin with: "job-", "eval-" or "campaign-".
const char* id_prefix(IdKind kind);
/// A fresh id of the kind. Random, not sequential: ids also name Redis keys, which outlive a
/// data folder.
std::string new_id(IdKind kind);
/// The id of the kind that `text` stands for, the same on every machine and build (a campaign's
/// step). Where `like` is a bare 16-digit id, the result is bare too: see is_id.
std::string derived_id(IdKind kind, const std::string& text, const std::string& like);
/// Whether `s` has the form of the kind's ids, or is 16 hex digits alone: the one form of every
/// kind before ids had kinds, which the jobs, evaluations and campaigns stored then keep. Nothing
/// else can name work, so a caller may refuse it before using it anywhere.
bool is_id(IdKind kind, const std::string& s);

}  // namespace locomod
