// The job commands: submit, list, status, watch, gauges, result, cancel, delete.
//   landslide submit SCENE.yaml [--set F=V]... [--priority P] [--label K=V]... [--request-id ID] [--wait] [-q]
//   landslide list [--state S]... [--label K=V]... [--limit N]
//   landslide status JOB | watch JOB [-q] | cancel JOB | delete JOB
//   landslide gauges JOB [--gauge NAME]... [--csv | --json] [--follow] [--after N]
//   landslide result JOB -o FILE
#include <openssl/evp.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "job_view.hpp"
#include "scenefile/report_text.hpp"
#include "scenefile/scene_file.hpp"

namespace landslide::cli {
namespace {

bool parse_label(const std::string& kv, google::protobuf::Map<std::string, std::string>& out) {
  const auto eq = kv.find('=');
  if (eq == std::string::npos || eq == 0) {
    std::cerr << "landslide: --label '" << kv << "': expected KEY=VALUE\n";
    return false;
  }
  out[kv.substr(0, eq)] = kv.substr(eq + 1);
  return true;
}

void print_job(const v1::Job& job, const GlobalOptions& global) {
  if (global.json) {
    std::cout << scenefile::message_to_json(job, false, false) << "\n";
  } else {
    std::cout << job_block(job);
  }
}

// SHA-256 over the chunks as they arrive.
class Sha256 {
 public:
  Sha256() : ctx_(EVP_MD_CTX_new(), EVP_MD_CTX_free) { EVP_DigestInit_ex(ctx_.get(), EVP_sha256(), nullptr); }
  void update(const std::string& data) { EVP_DigestUpdate(ctx_.get(), data.data(), data.size()); }
  std::string hex() {
    unsigned char out[EVP_MAX_MD_SIZE];
    unsigned int len = 0;
    EVP_DigestFinal_ex(ctx_.get(), out, &len);
    std::string s;
    char b[3];
    for (unsigned int i = 0; i < len; ++i) {
      std::snprintf(b, sizeof b, "%02x", out[i]);
      s += b;
    }
    return s;
  }

 private:
  std::unique_ptr<EVP_MD_CTX, void (*)(EVP_MD_CTX*)> ctx_;
};

Runner add_submit(CLI::App& app, const GlobalOptions& global) {
  auto* cmd = app.add_subcommand("submit", "queue a scene on the server (prints the job id)");
  struct Args {
    std::string path, request_id;
    std::vector<std::string> overrides, labels;
    int priority = 0;
    bool wait = false, quiet = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("scene", a->path, "scene file (YAML)")->required();
  cmd->add_option("--set", a->overrides, "override a field, e.g. resolution.dx=0.005")->type_name("FIELD=VALUE");
  cmd->add_option("--priority", a->priority, "higher runs first, [-100, 100]")->capture_default_str();
  cmd->add_option("--label", a->labels, "label the job, e.g. site=lake")->type_name("KEY=VALUE");
  cmd->add_option("--request-id", a->request_id, "idempotency key: a retried submit returns the same job");
  cmd->add_flag("--wait", a->wait, "watch the job to its end (exit code from its end state)");
  cmd->add_flag("-q,--quiet", a->quiet, "with --wait: no progress bar");
  return [cmd, a, &global]() -> int {
    if (!*cmd) return -1;
    const auto loaded = scenefile::load_scene_file(a->path, a->overrides);
    if (!loaded.ok()) {
      std::cerr << scenefile::format_report(scenefile::report_from_parse_issues(loaded.issues), a->path, "");
      return kInvalid;
    }
    v1::SubmitJobRequest request;
    *request.mutable_scenario() = loaded.scenario;
    request.set_priority(a->priority);
    request.set_request_id(a->request_id);
    for (const auto& kv : a->labels) {
      if (!parse_label(kv, *request.mutable_labels())) return kInvalid;
    }
    Connection conn(global);
    v1::Job job;
    auto ctx = conn.context();
    const auto status = conn.stub().SubmitJob(ctx.get(), request, &job);
    if (!status.ok()) return report_rpc_error("submit " + a->path, status);
    if (global.json) {
      std::cout << scenefile::message_to_json(job, false, false) << "\n" << std::flush;
    } else {
      std::cout << job.id() << "\n" << std::flush;
    }
    return a->wait ? watch_job(conn, global, job.id(), a->quiet) : kOk;
  };
}

Runner add_list(CLI::App& app, const GlobalOptions& global) {
  auto* cmd = app.add_subcommand("list", "your jobs, newest first");
  struct Args {
    std::vector<std::string> states, labels;
    int limit = 100;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--state", a->states, "only jobs in this state (queued, running, succeeded, failed, cancelled)");
  cmd->add_option("--label", a->labels, "only jobs with this label")->type_name("KEY=VALUE");
  cmd->add_option("--limit", a->limit, "at most this many jobs")->capture_default_str()->check(CLI::Range(1, 100000));
  return [cmd, a, &global]() -> int {
    if (!*cmd) return -1;
    v1::ListJobsRequest request;
    for (const auto& s : a->states) {
      std::string upper = "JOB_STATE_";
      for (char c : s) upper += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      v1::JobState st;
      if (!v1::JobState_Parse(upper, &st) || st == v1::JOB_STATE_UNSPECIFIED) {
        std::cerr << "landslide: --state '" << s << "': one of queued, running, succeeded, failed, cancelled\n";
        return kInvalid;
      }
      request.add_states(st);
    }
    for (const auto& kv : a->labels) {
      if (!parse_label(kv, *request.mutable_labels())) return kInvalid;
    }
    Connection conn(global);
    int shown = 0;
    if (!global.json) std::printf("%-18s  %-9s  %6s  %-20s  %-24s  %s\n", "JOB", "STATE", "DONE", "CREATED", "NAME", "OWNER");
    do {
      request.set_page_size(std::min(500, a->limit - shown));
      v1::ListJobsResponse page;
      auto ctx = conn.context();
      const auto status = conn.stub().ListJobs(ctx.get(), request, &page);
      if (!status.ok()) return report_rpc_error("list", status);
      for (const auto& j : page.jobs()) {
        std::cout << (global.json ? scenefile::message_to_json(j, false, false) : job_line(j)) << "\n";
        ++shown;
      }
      request.set_page_token(page.next_page_token());
    } while (!request.page_token().empty() && shown < a->limit);
    return kOk;
  };
}

// status, cancel and delete: one job id, one unary call.
Runner add_single(CLI::App& app, const GlobalOptions& global, const char* name, const char* help) {
  auto* cmd = app.add_subcommand(name, help);
  auto id = std::make_shared<std::string>();
  cmd->add_option("job", *id, "job id")->required();
  const std::string verb = name;
  return [cmd, id, verb, &global]() -> int {
    if (!*cmd) return -1;
    Connection conn(global);
    auto ctx = conn.context();
    grpc::Status status;
    v1::Job job;
    if (verb == "status") {
      v1::GetJobRequest r;
      r.set_job_id(*id);
      status = conn.stub().GetJob(ctx.get(), r, &job);
    } else if (verb == "cancel") {
      v1::CancelJobRequest r;
      r.set_job_id(*id);
      status = conn.stub().CancelJob(ctx.get(), r, &job);
    } else {
      v1::DeleteJobRequest r;
      r.set_job_id(*id);
      v1::DeleteJobResponse ignored;
      status = conn.stub().DeleteJob(ctx.get(), r, &ignored);
      if (status.ok()) {
        std::cerr << "deleted " << *id << "\n";
        return kOk;
      }
    }
    if (!status.ok()) return report_rpc_error(verb + " " + *id, status);
    print_job(job, global);
    return kOk;
  };
}

Runner add_watch(CLI::App& app, const GlobalOptions& global) {
  auto* cmd = app.add_subcommand("watch", "follow a job's progress to its end (exit code from its end state)");
  auto id = std::make_shared<std::string>();
  auto quiet = std::make_shared<bool>(false);
  cmd->add_option("job", *id, "job id")->required();
  cmd->add_flag("-q,--quiet", *quiet, "no progress bar; state changes only");
  return [cmd, id, quiet, &global]() -> int {
    if (!*cmd) return -1;
    Connection conn(global);
    return watch_job(conn, global, *id, *quiet);
  };
}

Runner add_gauges(CLI::App& app, const GlobalOptions& global) {
  auto* cmd = app.add_subcommand("gauges", "a job's wave-gauge samples (CSV by default)");
  struct Args {
    std::string id;
    std::vector<std::string> names;
    bool csv = false, follow = false;
    std::int64_t after = 0;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("job", a->id, "job id")->required();
  cmd->add_option("--gauge", a->names, "only this gauge (repeatable)");
  cmd->add_flag("--csv", a->csv, "CSV: t then one column per gauge (the default)");
  cmd->add_flag("--follow", a->follow, "keep streaming while the job runs");
  cmd->add_option("--after", a->after, "start at this sample index")->check(CLI::NonNegativeNumber);
  return [cmd, a, &global]() -> int {
    if (!*cmd) return -1;
    Connection conn(global);
    v1::StreamGaugesRequest request;
    request.set_job_id(a->id);
    for (const auto& n : a->names) request.add_gauges(n);
    request.set_after_sample(a->after);
    request.set_follow(a->follow);
    auto ctx = conn.stream_context();
    auto reader = conn.stub().StreamGauges(ctx.get(), request);
    v1::GaugeBatch batch;
    std::string header;
    while (reader->Read(&batch)) {
      if (global.json) {
        std::cout << scenefile::message_to_json(batch, false, false) << "\n" << std::flush;
        continue;
      }
      std::string h = "t";
      for (const auto& s : batch.series()) h += "," + s.gauge();
      if (h != header) std::cout << h << "\n";  // gauges at another interval start a new table
      header = h;
      for (int k = 0; k < batch.t_size(); ++k) {
        std::printf("%.9g", batch.t(k));
        for (const auto& s : batch.series()) std::printf(",%.9g", s.eta(k));
        std::printf("\n");
      }
      std::fflush(stdout);
    }
    const auto status = reader->Finish();
    return status.ok() ? kOk : report_rpc_error("gauges " + a->id, status);
  };
}

Runner add_result(CLI::App& app, const GlobalOptions& global) {
  auto* cmd = app.add_subcommand("result", "download a job's HDF5 result (checksum verified)");
  auto id = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("job", *id, "job id")->required();
  cmd->add_option("-o,--out", *out, "file to write (default JOB.h5)");
  return [cmd, id, out, &global]() -> int {
    if (!*cmd) return -1;
    const std::string path = out->empty() ? *id + ".h5" : *out;
    const std::string partial = path + ".part";
    Connection conn(global);
    v1::GetResultRequest request;
    request.set_job_id(*id);
    auto ctx = conn.stream_context();
    auto reader = conn.stub().GetResult(ctx.get(), request);
    v1::ResultChunk chunk;
    v1::ResultHeader header;
    std::ofstream file;
    Sha256 sha;
    std::int64_t bytes = 0;
    bool have_header = false;
    while (reader->Read(&chunk)) {
      if (chunk.has_header()) {
        header = chunk.header();
        have_header = true;
        file.open(partial, std::ios::binary | std::ios::trunc);
        if (!file) {
          std::cerr << "landslide: result: cannot write '" << partial << "'\n";
          ctx->TryCancel();
          return kOther;
        }
        continue;
      }
      if (!have_header) continue;
      file.write(chunk.data().data(), static_cast<std::streamsize>(chunk.data().size()));
      sha.update(chunk.data());
      bytes += static_cast<std::int64_t>(chunk.data().size());
    }
    const auto status = reader->Finish();
    file.close();
    if (!status.ok()) {
      std::filesystem::remove(partial);
      return report_rpc_error("result " + *id, status);
    }
    const std::string digest = sha.hex();
    if (!have_header || bytes != header.size_bytes() || digest != header.sha256() || !file) {
      std::filesystem::remove(partial);
      std::cerr << "landslide: result " << *id << ": the download does not match the server's size/checksum ("
                << bytes << " of " << header.size_bytes() << " bytes); try again\n";
      return kUnavailable;
    }
    std::filesystem::rename(partial, path);
    if (global.json) {
      std::cout << "{\"path\":\"" << path << "\",\"size_bytes\":" << bytes << ",\"sha256\":\"" << digest << "\"}\n";
    } else {
      std::cout << path << "\n";
      std::cerr << "wrote " << path << " (" << bytes << " bytes, sha256 " << digest << ")\n";
    }
    return kOk;
  };
}

}  // namespace

std::vector<Runner> add_job_commands(CLI::App& app, const GlobalOptions& global) {
  return {add_submit(app, global),
          add_list(app, global),
          add_single(app, global, "status", "a job's state, progress and estimate"),
          add_watch(app, global),
          add_gauges(app, global),
          add_result(app, global),
          add_single(app, global, "cancel", "stop a job (a running one keeps what it wrote)"),
          add_single(app, global, "delete", "remove a job and its files")};
}

}  // namespace landslide::cli
