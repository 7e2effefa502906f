id: syn-0051
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_r~1-1
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: walk_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1604267451420008, volume: 0.08164213787761425, height: 0.7764945652173912}
- {id: 1, label: LEG_B, length: 0.23418789784249006, volume: 0.2359411309062742, height: 0.2693014705882353}
- {id: 2, label: BODY, length: 0.022313853026251575, volume: 0.017815646785437643,
  height: 0.8046875}
- {id: 3, label: HEAD, length: 0.06851327760195496, volume: 0.104570100697134, height: 0.9140624999999999}
- {id: 4, label: LOWBODY, length: 0.09898607075543642, volume: 0.21564678543764523,
  height: 0.6484375}
- {id: 5, label: LEG_A, length: 0.2663552706134297, volume: 0.23160340821068937, height: 0.26442307692307687}
- {id: 6, label: ARM_A, length: 0.14921688501843655, volume: 0.11278079008520527,
  height: 0.6697443181818181}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
