#include "batch_record.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "import_report.hpp"
#include "text.hpp"

namespace brepscope::cli {

namespace {

Json member(const Json& o, const char* key) {
    if (o.is_object()) {
        const auto it = o.find(key);
        if (it != o.end())
            return *it;
    }
    return nullptr;
}

// The element of a list of solids whose "index" is i.
Json solid_at(const Json& part, std::size_t i) {
    const Json solids = member(part, "solids");
    if (solids.is_array())
        for (const Json& s : solids)
            if (member(s, "index") == Json(i))
                return s;
    return nullptr;
}

Json orders(const Json& list) {
    Json out = Json::array();
    if (list.is_array())
        for (const Json& g : list)
            out.push_back(member(g, "n"));
    return out;
}

std::string fixed(double v, int digits) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

}  // namespace

std::string_view status_of_exit_code(int code) {
    switch (code) {
        case 0:
            return "ok";
        case kExitIncomplete:
            return "incomplete";
        case kExitReadWithErrors:
            return "read_with_errors";
        case kExitUnreadable:
            return "unreadable";
        default:
            return "failed";
    }
}

bool worker_failed(std::string_view status) {
    return status == "timeout" || status == "crashed" || status == "out_of_memory" ||
           status == "failed";
}

int exit_code_of_status(std::string_view status) {
    if (status == "ok")
        return 0;
    if (status == "incomplete")
        return kExitIncomplete;
    if (status == "read_with_errors")
        return kExitReadWithErrors;
    return kExitUnreadable;  // unreadable, and every way a worker can fail
}

Json file_record(std::string_view path, const Json& analyze, int exit_code) {
    Json rec;
    rec["path"] = std::string(path);
    rec["status"] = std::string(status_of_exit_code(exit_code));
    rec["exit_code"] = exit_code;
    const Json info = member(analyze, "info");
    const Json cx = member(analyze, "complexity");
    const Json sym = member(analyze, "symmetry");
    Json summary;
    for (const char* key :
         {"schema", "length_unit", "tolerance", "entities", "brep_entities", "skipped_entities"})
        summary[key] = member(info, key);
    std::map<std::string, int> by_severity;
    const Json diags = member(info, "diagnostics");
    if (diags.is_array())
        for (const Json& d : diags)
            ++by_severity[member(d, "severity").is_string()
                              ? member(d, "severity").get<std::string>()
                              : std::string("unknown")];
    summary["diagnostics"] = by_severity;
    summary["suppressed_diagnostics"] = member(info, "suppressed_diagnostics");
    summary["solid_definitions"] = member(info, "solid_definitions");
    const Json free_shells = member(info, "free_shells");
    summary["free_shells"] = free_shells.is_array() ? free_shells.size() : 0;
    if (!member(info, "diagnostics").is_null() && diags.is_array() && !diags.empty())
        rec["message"] = member(diags[0], "message");
    else
        rec["message"] = member(cx, "error");
    rec["info"] = summary;
    rec["element_size"] = member(cx, "element_size");
    rec["axis"] = member(sym, "axis");
    Json solids = Json::array();
    const Json info_solids = member(info, "solids");
    const std::size_t n = info_solids.is_array() ? info_solids.size() : 0;
    for (std::size_t i = 0; i < n; ++i) {
        const Json is = solid_at(info, i), cs = solid_at(cx, i), ss = solid_at(sym, i);
        Json s;
        s["index"] = i;
        for (const char* key : {"step_id", "name", "faces", "edges", "vertices", "area", "volume",
                                "measures_complete"})
            s[key] = member(is, key);
        Json c;
        for (const char* key : {"complete", "error", "C", "log10_C", "verdict"})
            if (!member(cs, key).is_null())
                c[key] = member(cs, key);
        s["complexity"] = c;
        Json y;
        y["complete"] = member(ss, "complete");
        y["groups"] = orders(member(ss, "groups"));
        y["patterns"] = orders(member(ss, "patterns"));
        y["area_fraction"] = member(ss, "area_fraction");
        s["symmetry"] = y;
        solids.push_back(std::move(s));
    }
    rec["solids"] = std::move(solids);
    return rec;
}

Json failed_record(std::string_view path, std::string_view status, std::string_view message) {
    Json rec;
    rec["path"] = std::string(path);
    rec["status"] = std::string(status);
    rec["exit_code"] = nullptr;
    rec["message"] = std::string(message);
    rec["solids"] = Json::array();
    return rec;
}

Json outcome_record(std::string_view path, const WorkerOutcome& w, double timeout_seconds,
                    std::size_t max_memory_mb) {
    Json rec;
    if (!w.started) {
        rec = failed_record(path, "failed", "the worker could not be started: " + w.err);
    } else if (w.timed_out) {
        char msg[128];
        std::snprintf(msg, sizeof msg, "killed after the timeout of %g s", timeout_seconds);
        rec = failed_record(path, "timeout", msg);
    } else if (w.signal != 0) {
        std::string msg = "the worker crashed (" + signal_name(w.signal) + ")";
        if (max_memory_mb > 0)
            msg +=
                "; it may have run out of memory (limit " + std::to_string(max_memory_mb) + " MB)";
        rec = failed_record(path, "crashed", msg);
    } else {
        // The record is the worker's last line.
        std::string last;
        std::istringstream lines(w.out);
        for (std::string line; std::getline(lines, line);)
            if (!trimmed(line).empty())
                last = line;
        rec = Json::parse(last, nullptr, false);
        if (rec.is_discarded() || !rec.is_object() || rec.value("path", "") != std::string(path)) {
            std::string why = trimmed(w.err);
            if (why.size() > 500)
                why = why.substr(0, 500) + "...";
            rec = failed_record(path, "failed",
                                "the worker exited with code " + std::to_string(w.exit_code) +
                                    " and no record" + (why.empty() ? "" : ": " + why));
        }
    }
    if (rec.value("status", "") == "out_of_memory" && max_memory_mb > 0)
        rec["message"] = "ran out of memory (limit " + std::to_string(max_memory_mb) + " MB)";
    rec["seconds"] = w.seconds;
    rec["cpu_seconds"] = w.cpu_seconds;
    rec["peak_memory_mb"] = w.peak_memory_mb;
    return rec;
}

std::string record_line(const Json& record) {
    return json_text(record);
}

std::vector<std::string> worker_argv(const std::string& worker, const std::string& path,
                                     const std::optional<std::string>& element_size,
                                     const std::optional<std::string>& axis,
                                     std::size_t max_memory_mb) {
    std::vector<std::string> argv{worker, "batch-worker", path};
    if (max_memory_mb > 0)
        argv.insert(argv.end(), {"--max-memory", std::to_string(max_memory_mb)});
    if (element_size)
        argv.insert(argv.end(), {"--element-size", *element_size});
    if (axis)
        argv.insert(argv.end(), {"--axis", *axis});
    return argv;
}

std::string batch_summary_text(const std::vector<Json>& records, double wall_seconds) {
    std::map<std::string, std::size_t> statuses, verdicts;
    std::size_t solids = 0;
    for (const Json& r : records) {
        ++statuses[member(r, "status").is_string() ? member(r, "status").get<std::string>() : "?"];
        const Json ss = member(r, "solids");
        if (!ss.is_array())
            continue;
        for (const Json& s : ss) {
            ++solids;
            const Json v = member(member(s, "complexity"), "verdict");
            ++verdicts[v.is_string() ? v.get<std::string>() : std::string("no C")];
        }
    }
    std::ostringstream o;
    o << "batch: " << records.size() << " files";
    if (wall_seconds > 0.0)
        o << " in " << fixed(wall_seconds, 1) << " s ("
          << fixed(static_cast<double>(records.size()) / wall_seconds, 1) << " files/s)";
    o << "\n  by status:";
    for (const auto& [k, n] : statuses)
        o << " " << k << " " << n;
    o << "\n  " << solids << " solids by verdict:";
    for (const auto& [k, n] : verdicts)
        o << " " << k << " " << n;
    o << "\n";
    std::vector<const Json*> timed;
    for (const Json& r : records)
        if (member(r, "seconds").is_number())
            timed.push_back(&r);
    std::stable_sort(timed.begin(), timed.end(), [](const Json* a, const Json* b) {
        return member(*a, "seconds").get<double>() > member(*b, "seconds").get<double>();
    });
    if (!timed.empty()) {
        o << "  slowest:\n";
        for (std::size_t i = 0; i < std::min<std::size_t>(5, timed.size()); ++i)
            o << "    " << fixed(member(*timed[i], "seconds").get<double>(), 2) << " s  "
              << member(*timed[i], "status").get<std::string>() << "  "
              << member(*timed[i], "path").get<std::string>() << "\n";
    }
    return o.str();
}

std::string log10_c_histogram_svg(const std::vector<Json>& records, std::string_view title) {
    // Bins of a quarter decade; the range covers every value seen (at least -3 to 0).
    constexpr double kBin = 0.25;
    std::vector<double> values;
    for (const Json& r : records) {
        const Json ss = member(r, "solids");
        if (!ss.is_array())
            continue;
        for (const Json& s : ss) {
            const Json v = member(member(s, "complexity"), "log10_C");
            if (v.is_number() && std::isfinite(v.get<double>()))
                values.push_back(v.get<double>());
        }
    }
    double lo = -3.0, hi = 0.0;
    for (const double v : values) {
        lo = std::min(lo, std::floor(v / kBin) * kBin);
        hi = std::max(hi, (std::floor(v / kBin) + 1.0) * kBin);
    }
    const auto bins = static_cast<std::size_t>(std::lround((hi - lo) / kBin));
    std::vector<std::size_t> count(std::max<std::size_t>(bins, 1), 0);
    for (const double v : values) {
        const auto k =
            static_cast<std::size_t>(std::clamp(static_cast<long>(std::floor((v - lo) / kBin)), 0L,
                                                static_cast<long>(count.size()) - 1));
        ++count[k];
    }
    const std::size_t top = std::max<std::size_t>(1, *std::max_element(count.begin(), count.end()));
    const double width = 860, height = 480, left = 70, right = 20, upper = 50, lower = 60;
    const double plot_w = width - left - right, plot_h = height - upper - lower;
    const double bar_w = plot_w / static_cast<double>(count.size());
    std::ostringstream o;
    o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
    o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    o << "<text x=\"" << width / 2 << "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\">"
      << markup_escaped(title) << " (" << values.size() << " solids)</text>\n";
    for (std::size_t k = 0; k < count.size(); ++k) {
        const double h = plot_h * static_cast<double>(count[k]) / static_cast<double>(top);
        o << "<rect x=\"" << fixed(left + bar_w * static_cast<double>(k) + 1, 2) << "\" y=\""
          << fixed(upper + plot_h - h, 2) << "\" width=\"" << fixed(std::max(bar_w - 2, 1.0), 2)
          << "\" height=\"" << fixed(h, 2) << "\" fill=\"#4a78b5\"><title>"
          << fixed(lo + kBin * static_cast<double>(k), 2) << " to "
          << fixed(lo + kBin * static_cast<double>(k + 1), 2) << ": " << count[k]
          << "</title></rect>\n";
    }
    o << "<line x1=\"" << left << "\" y1=\"" << upper + plot_h << "\" x2=\"" << left + plot_w
      << "\" y2=\"" << upper + plot_h << "\" stroke=\"black\"/>\n";
    o << "<line x1=\"" << left << "\" y1=\"" << upper << "\" x2=\"" << left << "\" y2=\""
      << upper + plot_h << "\" stroke=\"black\"/>\n";
    for (double d = std::ceil(lo); d <= hi + 1e-9; d += 1.0) {
        const double x = left + plot_w * (d - lo) / (hi - lo);
        o << "<text x=\"" << fixed(x, 2) << "\" y=\"" << upper + plot_h + 18
          << "\" text-anchor=\"middle\">" << fixed(d, 0) << "</text>\n";
    }
    o << "<text x=\"" << left + plot_w / 2 << "\" y=\"" << height - 15
      << "\" text-anchor=\"middle\">log10 C, the meshing complexity (C = 1: sweepable)</text>\n";
    o << "<text x=\"" << left - 10 << "\" y=\"" << upper + 4 << "\" text-anchor=\"end\">" << top
      << "</text>\n";
    o << "<text x=\"" << left - 10 << "\" y=\"" << upper + plot_h
      << "\" text-anchor=\"end\">0</text>\n";
    o << "<text x=\"18\" y=\"" << upper + plot_h / 2
      << "\" text-anchor=\"middle\" transform=\"rotate(-90 18 " << upper + plot_h / 2
      << ")\">solids</text>\n";
    o << "</svg>\n";
    return o.str();
}

}  // namespace brepscope::cli
