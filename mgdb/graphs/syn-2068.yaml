id: syn-2068
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+lunge_l+hands_on_hips+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: lunge_l
  left_arm_pose: hands_on_hips
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.16026605433683527, volume: 0.09490762449592048,
  height: 0.6739130434782609}
- {id: 1, label: HEAD, length: 0.08140651361884353, volume: 0.11478945887648881, height: 0.8899456521739131}
- {id: 2, label: LEG_B, length: 0.24617998171076283, volume: 0.2503985745099878, height: 0.25615366919714744}
- {id: 3, label: BODY, length: 0.0752858460239418, volume: 0.18212510550501737, height: 0.6384863123993559}
- {id: 4, label: ARM_A, length: 0.2010205771086967, volume: 0.1674950764325237, height: 0.6976284584980239}
- {id: 5, label: UNLABELED, length: 0.016733523081601163, volume: 0.007127450060958456,
  height: 0.5088566827697264}
- {id: 6, label: LEG_A, length: 0.21910750411931873, volume: 0.18315671011910345,
  height: 0.26123188405797104}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
