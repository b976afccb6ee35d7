#pragma once
// The program's version and the source revision it was built from (git describe, "-dirty" when the
// work tree had uncommitted changes). Recorded in every result file.

namespace rigidcal {

const char* Version();
const char* SourceRevision();

}  // namespace rigidcal
