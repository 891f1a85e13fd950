"""The workspace domain: discovery, manifests, ordering, the devel space."""
