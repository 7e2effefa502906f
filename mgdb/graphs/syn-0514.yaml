id: syn-0514
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1649333184185968, volume: 0.10474065811489124, height: 0.7616438356164383}
- {id: 1, label: LEG_B, length: 0.2385163492857676, volume: 0.23580591187953148, height: 0.40293718375910165}
- {id: 2, label: BODY, length: 0.07495137873470128, volume: 0.17479085331846067, height: 0.6784083496412262}
- {id: 3, label: HEAD, length: 0.0902120002325349, volume: 0.12124930284439485, height: 0.896404109589041}
- {id: 4, label: LEG_A, length: 0.26599124882781383, volume: 0.2584495259341885, height: 0.26900933095096274}
- {id: 5, label: ARM_A, length: 0.16539570450058558, volume: 0.10496374790853316,
  height: 0.7616438356164383}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
