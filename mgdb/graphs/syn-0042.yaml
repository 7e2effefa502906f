id: syn-0042
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: variant
  name: arm_raised_l~1-1
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: arm_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1694733870765251, volume: 0.11478751764152421, height: 0.7398893146019582}
- {id: 1, label: HEAD, length: 0.07323833771433998, volume: 0.08797240081543044, height: 0.8079561042524007}
- {id: 2, label: BODY, length: 0.09094602632843579, volume: 0.2107574094401756, height: 0.6242283950617284}
- {id: 3, label: LEG_B, length: 0.2541727855732042, volume: 0.2606241179237886, height: 0.29629629629629634}
- {id: 4, label: LEG_A, length: 0.24520265643967634, volume: 0.20103496942135798,
  height: 0.2654320987654321}
- {id: 5, label: ARM_A, length: 0.10080419002654871, volume: 0.09048141759448017,
  height: 0.8127572016460907}
- {id: 6, label: LOWARM_A, length: 0.06616261684126985, volume: 0.0343421671632429,
  height: 0.9442573887018334}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [5, 6]
