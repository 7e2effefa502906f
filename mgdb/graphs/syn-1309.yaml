id: syn-1309
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: t_pose~1-2
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: t_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2414917995481929, volume: 0.2547385401263611, height: 0.2805735930735931}
- {id: 1, label: ARM_B, length: 0.16658805730015688, volume: 0.09880360263476273,
  height: 0.9072150072150073}
- {id: 2, label: LOWBODY, length: 0.08118680662937776, volume: 0.19962360532329615,
  height: 0.6823593073593073}
- {id: 3, label: LEG_A, length: 0.2369085338645248, volume: 0.23699421965317918, height: 0.29220779220779214}
- {id: 4, label: BODY, length: 0.014553848540152587, volume: 0.013711520365640543,
  height: 0.8037518037518038}
- {id: 5, label: HEAD, length: 0.07515840517932265, volume: 0.11036429627638124, height: 0.9090909090909091}
- {id: 6, label: ARM_A, length: 0.18411254893827242, volume: 0.08576421562037909,
  height: 0.7918258212375858}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
