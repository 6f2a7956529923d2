"""The plumbing every layer uses, and that knows nothing of navigation: user errors, atomic
files and locks, where the data lies, running jobs over cores or Ray, provenance, plane
geometry and plotting. Nothing here imports another `cirn_mj` layer."""
