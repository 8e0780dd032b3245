"""voxline.fast: the span-by-span line (filled by the fast issue)."""
