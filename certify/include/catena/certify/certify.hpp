// What the catena command and the Python package do alike with verify/:
//
//   check_options(options)        the numbers of VerifyOptions, each checked; InputError with one
//                                 line naming the option as the command spells it.
//   certify_by_verify(rep, robot, options)
//                                 runs verify_certificate on a report the tracer calls certified: it
//                                 stays certified only when verify accepts every item and the whole, and gets
//                                 counts.verified_* (per kind too), timings.verify and a note.
//                                 A report verify cannot read throws InputError.
//   verify_or_note(...)           the same, but such a report goes out uncertified, with a note.
//   trace(robot, options [, threads])
//                                 a slice traced (the 6-cable tracer, or the n > 6 one) and, when
//                                 certified, verified as above (`catena trace`). options come from
//                                 workspace::trace_options, which checks them. Bad input throws
//                                 InputError; a cancelled trace workspace::Cancelled.
#pragma once

#include "catena/report/report.hpp"
#include "catena/robots/robot.hpp"
#include "catena/verify/verify.hpp"
#include "catena/workspace/tracer.hpp"

namespace catena::verify {

void check_options(const VerifyOptions& options);

void certify_by_verify(workspace::Report& rep, const Robot& robot, const VerifyOptions& options);
void verify_or_note(workspace::Report& rep, const Robot& robot, const VerifyOptions& options);

// options.threads, progress and cancelled are also those of the verify pass.
workspace::Report trace(const Robot& robot, const workspace::TraceOptions& options);

}  // namespace catena::verify
