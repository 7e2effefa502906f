id: syn-4291
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_08:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_08.bvh
  frame: 90
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.09954208731824535, volume: 0.1733369026904029,
  height: 0.9224386724386724}
- {id: 1, label: ARM_B, length: 0.17350303671602776, volume: 0.10279748360326596,
  height: 0.7224092779648336}
- {id: 2, label: BODY, length: 0.02734408277848721, volume: 0.04015526703252576, height: 0.7992424242424242}
- {id: 3, label: ARM_A, length: 0.10892094523580657, volume: 0.07776736715299157,
  height: 0.7254120148856991}
- {id: 4, label: LOWBODY, length: 0.06790386606231745, volume: 0.12233971355909516,
  height: 0.7050505050505049}
- {id: 5, label: LEG_B, length: 0.276762393721634, volume: 0.2548520947664302, height: 0.3118137900746595}
- {id: 6, label: LEG_A, length: 0.24602358816748168, volume: 0.22875117119528846,
  height: 0.3487578487578487}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
