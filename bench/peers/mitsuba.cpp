#include "peers/mitsuba.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "error.h"

namespace tide::bench {
extern const char* const kMitsubaRenderPy;  // mitsuba_render.py, embedded at build time

namespace {
std::string quoted(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

struct Process {
    int status = -1;     // as from waitpid
    std::string output;  // stdout and stderr together
};

Process run(const std::vector<std::string>& argv) {
    std::string cmd;
    for (const std::string& a : argv) cmd += quoted(a) + " ";
    cmd += "2>&1";
    Process p;
    FILE* f = ::popen(cmd.c_str(), "r");
    if (!f) return p;
    char buf[4096];
    for (size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) p.output.append(buf, n);
    p.status = ::pclose(f);
    return p;
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);)
        if (l.find_first_not_of(" \t\r") != std::string::npos) out.push_back(l);
    return out;
}

// The line that says what went wrong: LLVM's fatal error where there is one (it aborts the
// process, so Python prints nothing after it), else the last line (a traceback's exception).
std::string failure(const Process& p) {
    std::vector<std::string> ls = lines(p.output);
    std::string why;
    for (const std::string& l : ls)
        if (l.rfind("LLVM ERROR", 0) == 0) why = l;
    if (why.size() > 200) why = why.substr(0, 200) + "...";
    if (!why.empty())
        why +=
            " (the libLLVM Dr.Jit loaded cannot compile its kernels: it needs LLVM >= 17 on "
            "x86; scripts/install-deps.sh --peers installs libllvm19, or set "
            "DRJIT_LIBLLVM_PATH)";
    if (why.empty() && !ls.empty()) why = ls.back();
    if (p.status == -1) why = "could not start the process";
    if (WIFSIGNALED(p.status))
        why += " (killed by signal " + std::to_string(WTERMSIG(p.status)) + ")";
    if (WIFEXITED(p.status) && WEXITSTATUS(p.status) == 127 && why.empty())
        why = "command not found";
    if (why.size() > 600) why = why.substr(0, 600) + "...";
    return why;
}

// The last line of the output that parses as a JSON object.
bool last_json(const std::string& output, nlohmann::json& j) {
    std::vector<std::string> ls = lines(output);
    for (auto it = ls.rbegin(); it != ls.rend(); ++it) {
        if (it->empty() || (*it)[0] != '{') continue;
        j = nlohmann::json::parse(*it, nullptr, false);
        if (!j.is_discarded() && j.is_object()) return true;
    }
    return false;
}

bool succeeded(const Process& p) {
    return p.status != -1 && WIFEXITED(p.status) && WEXITSTATUS(p.status) == 0;
}
}  // namespace

MitsubaDriver::MitsubaDriver(std::string python, const std::string& work_dir)
    : python_(std::move(python)), script_(work_dir + "/mitsuba_render.py") {
    std::ofstream f(script_);
    f << kMitsubaRenderPy;
    if (!f) throw Error("cannot write " + script_);
}

const char* MitsubaDriver::text() {
    return kMitsubaRenderPy;
}

MitsubaProbe MitsubaDriver::probe() const {
    MitsubaProbe m;
    // `import mitsuba` first, on its own, so that its failure reads as what it is.
    Process imp = run({python_, "-c", "import mitsuba"});
    if (!succeeded(imp)) {
        m.reason = failure(imp);
        return m;
    }
    Process p = run({python_, script_, "--probe"});
    nlohmann::json j;
    if (!succeeded(p) || !last_json(p.output, j)) {
        m.reason = failure(p);
        return m;
    }
    m.ok = true;
    m.mitsuba = j.value("mitsuba", "");
    m.drjit = j.value("drjit", "");
    m.libllvm = j.value("libllvm", "");
    m.variants = j.value("variants", std::vector<std::string>{});
    return m;
}

std::vector<std::string> MitsubaDriver::argv(const std::string& scene,
                                             const MitsubaSettings& s) const {
    return {python_,
            script_,
            scene,
            "--variant",
            s.variant,
            "--width",
            std::to_string(s.width),
            "--height",
            std::to_string(s.height),
            "--spp",
            std::to_string(s.spp),
            "--max-depth",
            std::to_string(s.max_depth),
            "--threads",
            std::to_string(s.threads),
            "--seed",
            std::to_string(s.seed),
            s.box_filter ? "--box-filter" : "--file-filter"};
}

MitsubaRun MitsubaDriver::render(const std::string& scene, const MitsubaSettings& s,
                                 const std::string& out) const {
    std::vector<std::string> argv = this->argv(scene, s);
    argv.insert(argv.end(), {"--out", out});
    if (s.passes > 0) {
        argv.insert(argv.end(), {"--passes", std::to_string(s.passes)});
    } else {
        argv.insert(argv.end(), {"--repeats", std::to_string(s.repeats)});
    }
    Process p = run(argv);
    MitsubaRun r;
    if (!succeeded(p) || !last_json(p.output, r.info)) {
        r.error = failure(p);
        return r;
    }
    r.ok = true;
    return r;
}

MitsubaSession::MitsubaSession(const MitsubaDriver& driver, const std::string& scene,
                               const MitsubaSettings& s) {
    std::vector<std::string> args = driver.argv(scene, s);
    args.push_back("--serve");
    std::vector<char*> cargs;
    for (std::string& a : args) cargs.push_back(a.data());
    cargs.push_back(nullptr);
    int to[2], from[2];
    if (::pipe(to) != 0) {
        error_ = "cannot make a pipe";
        return;
    }
    if (::pipe(from) != 0) {
        ::close(to[0]);
        ::close(to[1]);
        error_ = "cannot make a pipe";
        return;
    }
    pid_ = ::fork();
    if (pid_ == 0) {  // the child: only async-signal-safe calls before exec
        ::dup2(to[0], 0);
        ::dup2(from[1], 1);
        ::dup2(from[1], 2);
        ::close(to[0]);
        ::close(to[1]);
        ::close(from[0]);
        ::close(from[1]);
        ::execvp(cargs[0], cargs.data());
        ::_exit(127);
    }
    ::close(to[0]);
    ::close(from[1]);
    if (pid_ < 0) {
        ::close(to[1]);
        ::close(from[0]);
        error_ = "cannot fork";
        return;
    }
    to_ = ::fdopen(to[1], "w");
    from_ = ::fdopen(from[0], "r");
    next_json(info_);
}

MitsubaSession::~MitsubaSession() {
    if (to_) {
        std::fputs("\n", to_);
        std::fclose(to_);
    }
    if (from_) std::fclose(from_);
    if (pid_ > 0) ::waitpid(pid_, nullptr, 0);
}

bool MitsubaSession::next_json(nlohmann::json& j) {
    char buf[4096];
    while (from_ && std::fgets(buf, sizeof buf, from_)) {
        std::string line = buf;
        if (!line.empty() && line[0] == '{') {
            j = nlohmann::json::parse(line, nullptr, false);
            if (!j.is_discarded() && j.is_object()) return true;
        }
        output_ += line;
    }
    // The driver ended: its exit status and what it said.
    Process p;
    p.output = output_;
    if (pid_ > 0 && ::waitpid(pid_, &p.status, 0) == pid_) pid_ = -1;
    error_ = failure(p);
    if (error_.empty()) error_ = "the Mitsuba driver ended without an answer";
    return false;
}

double MitsubaSession::render(uint32_t seed, const std::string& out) {
    if (!ok()) return -1.0;
    std::fprintf(to_, "%u %s\n", seed, out.c_str());
    std::fflush(to_);
    nlohmann::json j;
    if (!next_json(j)) return -1.0;
    return j.value("seconds", -1.0);
}
}  // namespace tide::bench
