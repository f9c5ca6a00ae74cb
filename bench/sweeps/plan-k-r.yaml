# Throughput sweep of docs/maps.md ("On a cluster"): plans over the built-in scenario.
vary:
  k: {from: 1.2, to: 2.0, steps: 10}
  r: {from: 0.0, to: 0.3, steps: 10}
methods: [{plan: {nodes: 300, seed: 1}}]
