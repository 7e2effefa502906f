id: syn-1742
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: lunge_l~1-1
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: lunge_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1873665592065839, volume: 0.09828770436296799, height: 0.8664981617647058}
- {id: 1, label: HEAD, length: 0.08361624839637795, volume: 0.12556834671568154, height: 0.8745404411764707}
- {id: 2, label: BODY, length: 0.07267533172435223, volume: 0.17480893876366452, height: 0.6401654411764707}
- {id: 3, label: LEG_B, length: 0.24068870723277647, volume: 0.25181387249685594,
  height: 0.26393188854489164}
- {id: 4, label: ARM_A, length: 0.1815794528775037, volume: 0.09596594756699238, height: 0.8912197231833912}
- {id: 5, label: LEG_A, length: 0.23407370056240584, volume: 0.2535551900938377, height: 0.25630252100840334}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
