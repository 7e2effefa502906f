id: syn-1718
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: variant
  name: arm_raised_l~1-0
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: arm_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: HEAD, length: 0.09970812032816251, volume: 0.1217805151175812, height: 0.7522622345337027}
- {id: 1, label: ARM_B, length: 0.18253742940405218, volume: 0.10936916759985071,
  height: 0.5608359133126934}
- {id: 2, label: BODY, length: 0.09031624677666292, volume: 0.2273236282194849, height: 0.5581717451523548}
- {id: 3, label: LEG_B, length: 0.23126115352083293, volume: 0.2497200447928332, height: 0.24412094064949622}
- {id: 4, label: ARM_A, length: 0.08641932920499602, volume: 0.06980216498693544,
  height: 0.7419956140350877}
- {id: 5, label: LOWARM_A, length: 0.08788551015902302, volume: 0.020343411720791345,
  height: 0.9153766769865842}
- {id: 6, label: LEG_A, length: 0.22187221060627052, volume: 0.20166106756252336,
  height: 0.23157894736842102}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 6]
- [4, 5]
