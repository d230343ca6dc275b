#pragma once
// Forbidden: a private module's header among the installed ones.
