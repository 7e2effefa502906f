id: syn-0906
topology: BODY+HEAD_BODY_ARMS+HEAD_BODY_UPARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: arms_on_body~1-0
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_on_body
  seed: 1
  index: 0
  pose: arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.15300615215557195, volume: 0.14958583725840507,
  height: 0.6601851851851851}
- {id: 1, label: HEAD_BODY_UPARMS, length: 0.17011376538772435, volume: 0.3431866168588598,
  height: 0.8402777777777778}
- {id: 2, label: LOWBODY, length: 0.043755363982559706, volume: 0.04385252558063992,
  height: 0.60570987654321}
- {id: 3, label: BODY, length: 0.02099791453994997, volume: 0.024200097450056846,
  height: 0.6651234567901234}
- {id: 4, label: LEG_B, length: 0.28426447119496473, volume: 0.20578203670618805,
  height: 0.27810077519379844}
- {id: 5, label: LEG_A, length: 0.32786233273922916, volume: 0.23339288614585027,
  height: 0.26604938271604933}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
