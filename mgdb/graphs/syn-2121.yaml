id: syn-2121
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: variant
  name: arm_raised_l~1-0
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: arm_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.18357233424209377, volume: 0.10183614777671263,
  height: 0.5075030012004802}
- {id: 1, label: BODY, length: 0.0814840845729092, volume: 0.20920286114593317, height: 0.5200080032012806}
- {id: 2, label: UNLABELED, length: 0.011415508416895105, volume: 0.006267974338175651,
  height: 0.6122448979591837}
- {id: 3, label: HEAD, length: 0.10226512040319104, volume: 0.12506452326524592, height: 0.7117346938775508}
- {id: 4, label: LEG_B, length: 0.22466700335284004, volume: 0.2302190103974633, height: 0.21158008658008662}
- {id: 5, label: ARM_A, length: 0.07982307758619675, volume: 0.08369589263328663,
  height: 0.6989795918367346}
- {id: 6, label: LOWARM_A, length: 0.10807501952917196, volume: 0.022785930241132655,
  height: 0.8877551020408163}
- {id: 7, label: LEG_A, length: 0.20869785189670212, volume: 0.22092766020204996,
  height: 0.21436481569371935}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 7]
- [2, 3]
- [2, 5]
- [3, 5]
- [3, 6]
- [4, 7]
- [5, 6]
