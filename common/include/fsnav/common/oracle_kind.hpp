#pragma once
// What the simulated VLM may ask the simulator's ground truth (docs/oracle.md): the IDL's
// OracleKind itself. The proxy that asks and the sim that answers name the IDL's enumerators
// (fsnav_msg_ORACLE_*), so neither can drift from the other or from the wire.
#include "fsnav.h"  // idlc-generated types

namespace fsnav {

using OracleKind = fsnav_msg_OracleKind;

}  // namespace fsnav
