id: syn-1482
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: kick_r
nodes:
- {id: 0, label: LEG_B, length: 0.22526536299959188, volume: 0.22842899143551068,
  height: 0.3943376068376068}
- {id: 1, label: ARM_C, length: 0.3091208970787047, volume: 0.18688482679279048, height: 0.7839864537977744}
- {id: 2, label: LOWBODY, length: 0.06031503922678261, volume: 0.03911542886360731,
  height: 0.6841168091168092}
- {id: 3, label: BODY, length: 0.03906044151061604, volume: 0.07286207337338617, height: 0.737713675213675}
- {id: 4, label: HEAD, length: 0.07563399864943504, volume: 0.12693340150837273, height: 0.9030448717948717}
- {id: 5, label: LOWBODY, length: 0.04280918311970075, volume: 0.09957816694362777,
  height: 0.627730294396961}
- {id: 6, label: LEG_A, length: 0.24779507741516893, volume: 0.24619711108270484,
  height: 0.25393162393162394}
edges:
- [0, 5]
- [0, 6]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [5, 6]
