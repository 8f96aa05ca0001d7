// `tide batch JOBS.json`: renders a list of jobs, in turn on one device or, with --devices all,
// spread over every OpenCL device (one thread per device, each taking the next job). A job is
//   {"name": "box", "scene": "scenes/cornell-box.xml", "spp": 64, "time-limit": 30,
//    "out": ["box.exr", "box.png"], "options": {"width": 256, "max-depth": 4, "D": ["k=v"]}}
// where "options" are tide render's options without their dashes (app/render_args.h: parsed by
// the same code, so a bad option fails as it would on the command line); "spp", "samples",
// "time-limit" and "out" may also stand beside them. The file is a list of jobs or
// {"jobs": [...]}. Relative scene and output paths are taken from the jobs file's directory.
// Every job's outputs are checked before the first job starts (app/output_check.h): a job with
// an output that cannot be written fails at once, named on stderr, and is not run.
// A failing job (bad scene, bad option, device error) does not stop the others; a summary table
// follows, --report writes it as JSON, and the exit status is 1 when any job failed.
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <thread>
#include <unistd.h>

#include "app/commands.h"
#include "app/output_check.h"
#include "app/render_args.h"
#include "app/render_job.h"
#include "error.h"

namespace tide::app {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

struct BatchArgs {
    std::string jobs, devices, report;
    bool quiet = false;
};

struct Job {
    std::string name;
    std::vector<std::string> argv;  // tide render's arguments (the scene first)
    std::string parse_error;        // set when the job's JSON itself is wrong
    // Filled in by the run:
    std::string status = "not run", error, device;
    JobResult result;
};

// "max-depth": 4 -> --max-depth 4; "D": ["a=1"] -> -D a=1; "quiet": true -> --quiet.
void add_option(std::vector<std::string>& argv, const std::string& key, const json& v) {
    std::string flag = (key.size() == 1 ? "-" : "--") + key;
    if (v.is_array()) {
        for (const json& e : v) add_option(argv, key, e);
    } else if (v.is_boolean()) {
        if (v.get<bool>()) argv.push_back(flag);
    } else if (v.is_string()) {
        argv.insert(argv.end(), {flag, v.get<std::string>()});
    } else if (v.is_number_integer()) {
        argv.insert(argv.end(), {flag, std::to_string(v.get<long long>())});
    } else if (v.is_number()) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.17g", v.get<double>());
        argv.insert(argv.end(), {flag, buf});
    } else {
        throw Error("option \"" + key + "\": expected a string, number, boolean or list");
    }
}

std::string resolve(const fs::path& dir, const std::string& p, bool must_exist) {
    if (p.empty() || fs::path(p).is_absolute()) return p;
    fs::path q = dir / p;
    return !must_exist || fs::exists(q) ? q.string() : p;  // a built-in scene name stays
}

Job parse_job(const json& j, size_t index, const fs::path& dir) {
    Job job;
    job.name = "job" + std::to_string(index + 1);
    try {
        if (!j.is_object()) throw Error("a job is a JSON object");
        if (j.contains("name")) job.name = j.at("name").get<std::string>();
        if (!j.contains("scene")) throw Error("no \"scene\"");
        job.argv.push_back(resolve(dir, j.at("scene").get<std::string>(), true));
        auto add_outputs = [&](const json& v) {
            for (const json& o : v.is_array() ? v : json::array({v}))
                job.argv.insert(job.argv.end(),
                                {"--out", resolve(dir, o.get<std::string>(), false)});
        };
        for (const auto& [key, v] : j.items()) {
            if (key == "name" || key == "scene") continue;
            if (key == "options") {
                if (!v.is_object()) throw Error("\"options\" must be an object");
                for (const auto& [k, ov] : v.items())
                    k == "out" ? add_outputs(ov) : add_option(job.argv, k, ov);
            } else if (key == "out") {
                add_outputs(v);
            } else if (key == "spp" || key == "samples" || key == "time-limit") {
                add_option(job.argv, key, v);
            } else {
                throw Error("unknown key \"" + key +
                            "\" (name, scene, spp, samples, time-limit, out, options)");
            }
        }
    } catch (const std::exception& e) {  // json::exception or Error
        job.parse_error = e.what();
    }
    return job;
}

std::vector<Job> read_jobs(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw Error(path + ": cannot read");
    json doc;
    try {
        doc = json::parse(in);
    } catch (const json::parse_error& e) {
        throw Error(path + ": " + e.what());
    }
    const json& list = doc.is_object() && doc.contains("jobs") ? doc.at("jobs") : doc;
    if (!list.is_array()) throw Error(path + ": expected a list of jobs or {\"jobs\": [...]}");
    std::vector<Job> jobs;
    fs::path dir = fs::absolute(path).parent_path();
    for (size_t i = 0; i < list.size(); ++i) jobs.push_back(parse_job(list[i], i, dir));
    return jobs;
}

// A job's arguments through tide render's own option parser. Throws tide::Error.
RenderArgs job_args(const Job& job) {
    if (!job.parse_error.empty()) throw Error(job.parse_error);
    RenderArgs a;
    CLI::App cli("job " + job.name);
    add_render_options(&cli, a);
    std::vector<const char*> argv = {"render"};
    for (const std::string& s : job.argv) argv.push_back(s.c_str());
    try {
        cli.parse(static_cast<int>(argv.size()), argv.data());
    } catch (const CLI::ParseError& e) {
        throw Error(e.what());
    }
    note_given_options(&cli, a);
    return a;
}

// Before the first job starts: every job's outputs (app/output_check.h). A job with a bad one
// fails now, named on stderr, and is not run; the others run. Jobs whose options do not parse
// are left to run_job, which fails them with the parser's message.
void check_job_outputs(std::vector<Job>& jobs) {
    for (Job& job : jobs) {
        std::string problems;
        try {
            problems = output_problems(job_args(job).outputs, "--out");
        } catch (const Error&) {
            continue;
        }
        if (problems.empty()) continue;
        job.status = "failed";
        job.error = problems;
        std::fprintf(stderr, "tide: error: job %s: %s\n", job.name.c_str(), problems.c_str());
    }
}

// One job on one device.
void run_job(Job& job, const DeviceInfo& device, const std::atomic<bool>* stop) {
    job.device = device.name;
    try {
        RenderArgs a = job_args(job);
        a.quiet = true;
        job.result = render_to_files(a, device, stop);
        job.status = job.result.complete ? "ok" : "partial";
    } catch (const std::exception& e) {  // tide::Error, cl::Error, anything else
        job.status = "failed";
        job.error = e.what();
    }
}

void print_table(const std::vector<Job>& jobs) {
    std::printf("\n%-16s %-8s %9s %9s %11s %-22s %s\n", "job", "status", "spp", "seconds",
                "samples/s", "mean +- s.e.", "device / error");
    for (const Job& j : jobs) {
        const JobResult& r = j.result;
        char mean[64] = "";
        if (j.status == "ok" || j.status == "partial")
            std::snprintf(mean, sizeof mean, "%.5g +- %.2g", r.error.mean, r.error.mean_std_error);
        std::printf("%-16s %-8s %9.2f %9.2f %11s %-22s %s\n", j.name.c_str(), j.status.c_str(),
                    r.spp, r.seconds, format_count(r.samples_per_second).c_str(), mean,
                    j.status == "failed" ? j.error.c_str() : j.device.c_str());
    }
}

void write_report(const std::string& path, const std::vector<Job>& jobs) {
    json list = json::array();
    size_t failed = 0;
    for (const Job& j : jobs) {
        const JobResult& r = j.result;
        failed += j.status == "failed";
        list.push_back({{"name", j.name},
                        {"status", j.status},
                        {"error", j.error},
                        {"device", j.device},
                        {"arguments", j.argv},
                        {"spp", r.spp},
                        {"seconds", r.seconds},
                        {"setup_seconds", r.setup_seconds},
                        {"samples_per_second", r.samples_per_second},
                        {"mean", r.error.mean},
                        {"mean_std_error", r.error.mean_std_error},
                        {"rms_std_error", r.error.rms_std_error},
                        {"paths", r.paths},
                        {"bytes_per_path", r.bytes_per_path},
                        {"outputs", r.outputs}});
    }
    json doc = {{"jobs", list}, {"total", jobs.size()}, {"failed", failed}};
    fs::path target(path);
    fs::path tmp = target.parent_path() /
                   ("." + target.filename().string() + ".tmp" + std::to_string(getpid()));
    {
        std::ofstream out(tmp);
        out << doc.dump(2) << "\n";
        if (!out) throw Error(path + ": cannot write the report");
    }
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec) throw Error(path + ": cannot write the report: " + ec.message());
}

int run_batch(const BatchArgs& a) {
    std::vector<Job> jobs = read_jobs(a.jobs);
    check_job_outputs(jobs);
    std::vector<DeviceInfo> devices;
    if (a.devices == "all") {
        devices = list_devices();
        if (devices.empty()) throw Error("--devices all: no OpenCL devices");
    } else {
        devices.push_back(select_device(a.devices));
    }
    if (!a.quiet)
        std::printf("tide batch: %zu jobs on %zu device%s\n", jobs.size(), devices.size(),
                    devices.size() == 1 ? "" : "s");
    StopOnSignals signals;
    std::atomic<size_t> next{0};
    std::mutex print;
    auto worker = [&](const DeviceInfo& device) {
        for (size_t i; (i = next++) < jobs.size() && !signals.stopped();) {
            if (jobs[i].status != "failed") run_job(jobs[i], device, signals.flag());
            if (a.quiet) continue;
            std::lock_guard<std::mutex> lock(print);
            std::printf("[%zu/%zu] %s: %s%s%s\n", i + 1, jobs.size(), jobs[i].name.c_str(),
                        jobs[i].status.c_str(), jobs[i].error.empty() ? "" : ": ",
                        jobs[i].error.c_str());
            std::fflush(stdout);
        }
    };
    std::vector<std::thread> threads;
    for (const DeviceInfo& d : devices) threads.emplace_back(worker, std::cref(d));
    for (std::thread& t : threads) t.join();
    size_t failed = 0;
    for (const Job& j : jobs) failed += j.status == "failed";
    if (!a.quiet) print_table(jobs);
    if (!a.report.empty()) write_report(a.report, jobs);
    if (signals.stopped()) return 128 + signals.signal();
    if (!a.quiet) std::printf("%zu of %zu jobs failed\n", failed, jobs.size());
    return failed ? 1 : 0;
}
}  // namespace

Command add_batch_command(CLI::App& app) {
    auto a = std::make_shared<BatchArgs>();
    CLI::App* batch = app.add_subcommand("batch", "render a list of jobs (JSON)");
    batch->add_option("jobs", a->jobs, "jobs file (JSON)")->required()->check(CLI::ExistingFile);
    batch->add_option("--devices", a->devices,
                      "all: spread the jobs over every OpenCL device, one thread each; else a "
                      "--device spec (default: the first GPU, else the first device)");
    batch->add_option("--report", a->report, "write the results as JSON here");
    batch->add_flag("--quiet,-q", a->quiet, "print nothing but errors");
    return {batch, [a] { return run_batch(*a); }};
}
}  // namespace tide::app
