#include "engine/communicator.h"

#include <cstdlib>

namespace gouge {

namespace {

class SerialCommunicator final : public Communicator {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  void max_in_place(std::span<double>) override {}
  void sum_in_place(std::span<std::int64_t>) override {}
  Bytes send_receive(const Bytes& message, int, int) override { return message; }
  Bytes send_receive(const Bytes& message, int, int, std::size_t) override { return message; }
  void send_receive_all(std::span<const Exchange> exchanges, std::span<Bytes> received) override {
    for (std::size_t k = 0; k < exchanges.size(); ++k) received[k] = exchanges[k].message;
  }
  std::vector<Bytes> gather_to_root(const Bytes& message) override { return {message}; }
  Bytes broadcast_from_root(const Bytes& message) override { return message; }
  [[noreturn]] void abort(int exit_code) override { std::exit(exit_code); }
};

Communicator* g_world = nullptr;

}  // namespace

Communicator& serial_communicator() {
  static SerialCommunicator serial;
  return serial;
}

Communicator& world_communicator() { return g_world ? *g_world : serial_communicator(); }

void set_world_communicator(Communicator* comm) { g_world = comm; }

}  // namespace gouge
