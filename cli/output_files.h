// Writes a set of output files all or nothing: each goes to a temporary file in the target
// directory first, and only when every one is complete are they renamed into place; when one
// rename fails, the targets renamed so far get their previous files back. So a failure leaves the
// targets as they were, and a kill never leaves a partial file (rename is atomic within a file
// system). The hidden names used on the way are short, whatever the targets' names. Built on the
// parts of the one atomic writer (base/atomic_file.h); the set and its restore are the CLI's.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace fenyx::cli {

struct OutputFile {
  std::string path;
  std::string contents;
};

// Returns false with a one-line reason; then every target is as it was before the call.
bool writeFilesAtomically(const std::vector<OutputFile>& files, std::string& error);

// Why `dir` can be neither used nor created as an output directory ("is not a directory"), or ""
// when it is a directory or its nearest existing ancestor is one.
std::string outputDirProblem(const std::string& dir);

// The longest name a file may have in a folder (NAME_MAX on Linux).
inline constexpr size_t kMaxFileNameBytes = 255;

// The first of the files whose name (its last path component) is longer than kMaxFileNameBytes;
// "" when none is.
std::string overlongFileName(const std::vector<OutputFile>& files);

// What is wrong with --depfile's path before anything is compiled ("" when nothing is): a folder
// there, or a folder to hold it that cannot be made (outputDirProblem). Its folder is created when
// missing, as the output directory is (it is often inside it).
std::string depfileProblem(const std::string& path);

// Creates the output directory with its parents when it is missing; false with *error when it
// cannot be made (a permission, a file put in the way since the run began).
bool createOutputDir(const std::string& dir, std::string& error);

}  // namespace fenyx::cli
