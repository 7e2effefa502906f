id: syn-1706
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: t_pose~1-2
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: t_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.15362656441006725, volume: 0.09280411193603655,
  height: 0.9175824175824175}
- {id: 1, label: LEG_B, length: 0.23618982230061514, volume: 0.24624024367028363,
  height: 0.2837788688852519}
- {id: 2, label: BODY, length: 0.07982544111521374, volume: 0.2037883114410813, height: 0.6789844142785321}
- {id: 3, label: UNLABELED, length: 0.01733209688107434, volume: 0.009232819341328765,
  height: 0.8012820512820512}
- {id: 4, label: HEAD, length: 0.07970196501854601, volume: 0.12088330477822198, height: 0.9102564102564101}
- {id: 5, label: LEG_A, length: 0.22020098270150693, volume: 0.2253950123738816, height: 0.2821462488129154}
- {id: 6, label: ARM_A, length: 0.17326520063151646, volume: 0.09975252236817056,
  height: 0.7975912975912977}
- {id: 7, label: UNLABELED, length: 0.03985792694146015, volume: 0.0019036740909956218,
  height: 0.7252747252747251}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
- [6, 7]
