#include "app/output_check.h"

#include "error.h"
#include "render/image_io.h"

namespace tide::app {
std::string output_problems(const std::vector<std::string>& paths, const std::string& option) {
    std::string all;
    for (const std::string& p : paths) {
        std::string why = image_output_problem(p);
        if (why.empty()) continue;
        all += (all.empty() ? "" : "; ") + option + " " + p + ": cannot write the image: " + why;
    }
    return all;
}

void check_outputs(const std::vector<std::string>& paths, const std::string& option) {
    std::string problems = output_problems(paths, option);
    if (!problems.empty()) throw Error(problems);
}
}  // namespace tide::app
