id: syn-4680
topology: ARM+BODY+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:1005
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 1005
nodes:
- {id: 0, label: LEG_A, length: 0.27030910677157727, volume: 0.22527763088313063,
  height: 0.2725257437070937}
- {id: 1, label: BODY_ARM, length: 0.11960940015519005, volume: 0.12185540530331647,
  height: 0.6267414860681114}
- {id: 2, label: BODY, length: 0.04080930755324465, volume: 0.039208279821711864,
  height: 0.6237207602339181}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.16059623635301112, volume: 0.3120042305658382,
  height: 0.835357624831309}
- {id: 4, label: LEG_B, length: 0.2626925431018254, volume: 0.22633527234267584, height: 0.26532754759238514}
- {id: 5, label: ARM_A, length: 0.14598340606515162, volume: 0.07531918108332705,
  height: 0.6571319603356218}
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
