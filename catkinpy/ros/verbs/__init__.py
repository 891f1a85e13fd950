"""The verbs that talk to the graph (topic echo/hz/bw/pub, service call,
node ping, param ...) as jobs: plain-data arguments in, text out through an
Output. The CLI runs a job in its own process (`--no-daemon`) or has the
graph daemon run it (daemon/session.py): the same code writes the same
text either way."""
