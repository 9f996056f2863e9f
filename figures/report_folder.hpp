#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

// A report is a folder (report.md, data, scripts, figures) that appears whole or not
// at all: it is built in a hidden sibling folder and renamed into place.
namespace bijam {

// The absolute path of the report folder `output`. Throws InputError unless it is
// absent, an empty folder, or a folder whose report.md starts with the line `marker`
// and which holds nothing a report does not write (a previous report of the same kind,
// which will be replaced); so it can be called before any long work, and nothing but a
// report is ever replaced. With `force`, a report of another kind is replaced too;
// never a folder holding anything a report does not write. Its parent folder must
// exist (the rule of every output).
std::filesystem::path check_report_folder(const std::string& output, const std::string& marker,
                                          bool force = false);

// The entries of dir a report does not write (anything but regular .md, .png, .pdf, .svg,
// .gp and .dat files), sorted; and the refusal (InputError) when there are any.
std::vector<std::string> foreign_files(const std::filesystem::path& dir);
void refuse_foreign_files(const std::filesystem::path& dir, const std::string& output);

// Calls build(temp) on a fresh hidden folder beside target, then renames it onto
// target (replacing a previous report there). If build throws, the temporary, and
// any parent folders made for it, are removed, an earlier report is left intact,
// and the exception is rethrown.
void publish_report_folder(const std::filesystem::path& target,
                           const std::function<void(const std::filesystem::path& temp)>& build);

// Writes a text file inside a folder that is being built (write_text_atomically, so it
// is on disk before the folder is renamed); throws InputError on failure.
void write_report_file(const std::filesystem::path& path, const std::string& text);

} // namespace bijam
