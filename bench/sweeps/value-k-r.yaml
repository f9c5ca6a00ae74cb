# Throughput sweep of docs/maps.md ("On a cluster"): the one-by-one policy, 20,000 cases.
vary:
  k: {from: 1.05, to: 2.0, steps: 200}
  r: {from: 0.0, to: 0.5, steps: 100}
methods: [value]
