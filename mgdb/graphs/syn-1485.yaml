id: syn-1485
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.19513017009861514, volume: 0.12966442953020133,
  height: 0.8998510796723753}
- {id: 1, label: LEG_B, length: 0.2555161454988632, volume: 0.2598657718120805, height: 0.2568875651526433}
- {id: 2, label: BODY, length: 0.07721249172784636, volume: 0.1883221476510067, height: 0.6716306775874907}
- {id: 3, label: LEG_A, length: 0.21092717808289307, volume: 0.2395973154362416, height: 0.46279715961716583}
- {id: 4, label: HEAD, length: 0.0660838444931671, volume: 0.0661744966442953, height: 0.8724440116845181}
- {id: 5, label: ARM_A, length: 0.19513017009861516, volume: 0.1163758389261745, height: 0.9002233804914372}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
