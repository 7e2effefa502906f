id: syn-1522
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+lunge_l+a_pose+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: lunge_l
  left_arm_pose: a_pose
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LEG_B, length: 0.23728620641958484, volume: 0.19557687183586464,
  height: 0.24149776709034698}
- {id: 1, label: ARM_B, length: 0.19473321614357186, volume: 0.15174527045030642,
  height: 0.6868268434134216}
- {id: 2, label: BODY, length: 0.07935606631469791, volume: 0.19291233679722886, height: 0.6329743164871582}
- {id: 3, label: UNLABELED, length: 0.013195873140937541, volume: 0.006394884092725818,
  height: 0.7605633802816902}
- {id: 4, label: HEAD, length: 0.07752985741420293, volume: 0.10951239008792964, height: 0.8873239436619719}
- {id: 5, label: LEG_A, length: 0.23517344380911953, volume: 0.24433786304289898,
  height: 0.2858514724711908}
- {id: 6, label: ARM_A, length: 0.16272533675788534, volume: 0.09952038369304556,
  height: 0.7071393880524526}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
