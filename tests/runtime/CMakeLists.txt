# Runtime: filled in by the runtime work.
