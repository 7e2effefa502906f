id: syn-2332
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+lunge_l+a_pose+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: lunge_l
  left_arm_pose: a_pose
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWARM_A, length: 0.10438986121471898, volume: 0.07812851465846891,
  height: 0.6101651186790505}
- {id: 1, label: BODY, length: 0.07860820531122636, volume: 0.04611231911224413, height: 0.7133665966386553}
- {id: 2, label: ARM_B, length: 0.0776287321974804, volume: 0.06230786533703231, height: 0.785845588235294}
- {id: 3, label: LEG_B, length: 0.20402022969570494, volume: 0.21736522456324509,
  height: 0.2787493375728669}
- {id: 4, label: LOWBODY, length: 0.06912619618700491, volume: 0.12364099872535052,
  height: 0.6391369047619048}
- {id: 5, label: HEAD, length: 0.07965588409061111, volume: 0.12746494713953663, height: 0.8815960207612459}
- {id: 6, label: ARM_A, length: 0.1732488838179392, volume: 0.1101447102046937, height: 0.6985906862745097}
- {id: 7, label: LEG_A, length: 0.21332200748531419, volume: 0.23483542025942863,
  height: 0.26052128168340505}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 7]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
