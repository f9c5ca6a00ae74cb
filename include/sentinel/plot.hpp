// Figures (Cairo: SVG, PNG, PDF by extension) and the self-contained HTML viewer.
// (Stub: being written.)
#pragma once
