id: syn-3497
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1959579657966943, volume: 0.169157202630006, height: 0.7167352537722907}
- {id: 1, label: LEG_B, length: 0.20046206851901782, volume: 0.19898386132695756,
  height: 0.26627384960718303}
- {id: 2, label: UNLABELED, length: 0.01560617573889529, volume: 0.008487746563060372,
  height: 0.5432098765432098}
- {id: 3, label: BODY, length: 0.06609610005995273, volume: 0.12504482964734012, height: 0.6489197530864198}
- {id: 4, label: HEAD, length: 0.09295373355791646, volume: 0.12671846981470414, height: 0.8820987654320988}
- {id: 5, label: UNLABELED, length: 0.010645951834003563, volume: 0.007890017931858936,
  height: 0.5432098765432098}
- {id: 6, label: ARM_A, length: 0.19852556662581183, volume: 0.17142857142857143,
  height: 0.7130463797130463}
- {id: 7, label: LEG_A, length: 0.21975243786770798, volume: 0.19228930065750152,
  height: 0.23834719072814312}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
