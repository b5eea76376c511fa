// Open CASCADE reference records for a whole library of STEP files (see occt_reference.cpp).
#pragma once

namespace brepscope::bench {

/// `compare_occt --reference OUT.jsonl [options] FILE|DIR...`: one record per file, each file
/// read in its own child process; returns the exit status.
int run_reference(int argc, char** argv);

/// `compare_occt --reference-child FILE LABEL EPS MESH FACES`: the child's side; writes one
/// record to file descriptor 3.
int run_reference_child(int argc, char** argv);

}  // namespace brepscope::bench
