id: syn-4302
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 90
nodes:
- {id: 0, label: ARM_A, length: 0.15739659534496964, volume: 0.08431320149652594,
  height: 0.7085218702865761}
- {id: 1, label: LEG_A, length: 0.25007192074902684, volume: 0.242116515232496, height: 0.2874649859943977}
- {id: 2, label: BODY, length: 0.03142171339998978, volume: 0.06293425975414217, height: 0.796078431372549}
- {id: 3, label: HEAD, length: 0.07561299062707291, volume: 0.12413148049171566, height: 0.9187091503267972}
- {id: 4, label: LOWBODY, length: 0.07329143932694085, volume: 0.15152324959914484,
  height: 0.676470588235294}
- {id: 5, label: LEG_B, length: 0.26427004637001605, volume: 0.24679315873864244,
  height: 0.2855677154582764}
- {id: 6, label: ARM_B, length: 0.14793529418198395, volume: 0.08818813468733298,
  height: 0.6585677749360613}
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
