id: syn-0075
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_r~1-1
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 1
  pose: arm_on_body_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.29547888012311163, volume: 0.22136713444997735,
  height: 0.2533294163728946}
- {id: 1, label: HEAD_UPARM, length: 0.09919628083693059, volume: 0.1631205673758865,
  height: 0.891891891891892}
- {id: 2, label: BODY_ARM, length: 0.10503245860169791, volume: 0.2548664554096876,
  height: 0.6751457339692635}
- {id: 3, label: LEG_A, length: 0.2832093309091185, volume: 0.2548664554096876, height: 0.27237876174046377}
- {id: 4, label: ARM_A, length: 0.21708304952914145, volume: 0.10577938735476083,
  height: 0.777027027027027}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
