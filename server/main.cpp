// landslided: the landslide-wave simulation daemon.
//
//   landslided [--listen 127.0.0.1:50051] [--data-dir DIR] [--max-particles N] [--max-message-bytes B]
//
// Prints "landslided listening on HOST:PORT" on stdout once it accepts calls (with the real
// port when --listen asks for port 0), so scripts and tests can wait on that line.
// SIGTERM / SIGINT: stop accepting, finish calls in flight, exit 0.
#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/grpcpp.h>
#include <grpcpp/health_check_service_interface.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <thread>

#include "api/landslide_service.hpp"

int main(int argc, char** argv) {
  CLI::App app{"landslided: queues and runs SPH landslide-wave jobs, streams their progress and gauges"};
  std::string listen = "127.0.0.1:50051";
  std::string data_dir = "data";
  int max_message_bytes = 16 * 1024 * 1024;
  landslide::scene::Limits limits;
  app.add_option("--listen", listen, "address to listen on (loopback unless configured)")->capture_default_str();
  app.add_option("--data-dir", data_dir, "directory for the job store and results")->capture_default_str();
  app.add_option("--max-particles", limits.max_particles, "largest job accepted, in particles")->capture_default_str();
  app.add_option("--max-message-bytes", max_message_bytes, "largest request accepted")
      ->check(CLI::Range(1024, 1 << 30))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  // Structured log lines on stderr, one per event; stdout carries only the "listening" line.
  spdlog::set_default_logger(spdlog::stderr_logger_mt("landslided"));
  spdlog::set_pattern("%Y-%m-%dT%H:%M:%S.%e%z level=%l %v");

  std::error_code ec;
  std::filesystem::create_directories(data_dir, ec);
  if (ec) {
    std::cerr << "landslided: cannot create data directory '" << data_dir << "': " << ec.message() << "\n";
    return 2;
  }

  // Block the shutdown signals in every thread; one thread waits for them synchronously.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  landslide::server::LandslideService service(limits);
  grpc::ServerBuilder builder;
  int port = 0;
  builder.AddListeningPort(listen, grpc::InsecureServerCredentials(), &port);
  builder.SetMaxReceiveMessageSize(max_message_bytes);
  builder.RegisterService(&service);
  std::unique_ptr<grpc::Server> server = builder.BuildAndStart();
  if (!server || port == 0) {
    std::cerr << "landslided: cannot listen on '" << listen << "'\n";
    return 2;
  }
  const std::string host = listen.substr(0, listen.rfind(':'));
  spdlog::info("event=listening address={}:{} data_dir={}", host, port, data_dir);
  std::cout << "landslided listening on " << host << ":" << port << std::endl;

  std::thread waiter([&] {
    int sig = 0;
    sigwait(&signals, &sig);
    spdlog::info("event=shutdown signal={}", sig);
    server->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(10));
  });
  server->Wait();
  waiter.join();
  spdlog::info("event=stopped");
  return 0;
}
