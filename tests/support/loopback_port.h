#pragma once
// A free TCP port on 127.0.0.1 for the servers tests start (PostgreSQL, Slurm).

namespace eiha::testing {

/// A TCP port on 127.0.0.1 nobody listens on right now (0 if none could be found).
int freeLoopbackPort();

}  // namespace eiha::testing
