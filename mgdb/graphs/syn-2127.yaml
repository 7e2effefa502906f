id: syn-2127
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_l~1-0
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: walk_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.21626036860442158, volume: 0.21030203349282295,
  height: 0.3053018772196854}
- {id: 1, label: ARM_B, length: 0.15701856794204713, volume: 0.12036483253588517,
  height: 0.7431506849315067}
- {id: 2, label: LOWBODY, length: 0.08645029780590426, volume: 0.2042464114832536,
  height: 0.6569970453935}
- {id: 3, label: BODY, length: 0.020703288392923635, volume: 0.023923444976076555,
  height: 0.7876712328767123}
- {id: 4, label: LEG_A, length: 0.2578314873875791, volume: 0.24095394736842105, height: 0.239677450694647}
- {id: 5, label: HEAD, length: 0.07960474210248722, volume: 0.12215909090909091, height: 0.9041095890410956}
- {id: 6, label: ARM_A, length: 0.18213124776463704, volume: 0.07805023923444976,
  height: 0.7338551859099804}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
