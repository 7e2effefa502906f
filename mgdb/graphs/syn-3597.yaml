id: syn-3597
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+kick_r+walk_r+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: kick_r
  left_arm_pose: walk_r
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: ARM_B, length: 0.10204237663412687, volume: 0.09492917509820259,
  height: 0.8356209150326797}
- {id: 1, label: UNLABELED, length: 0.02983663231598146, volume: 0.0031543863825735027,
  height: 0.9235294117647059}
- {id: 2, label: HEAD_UPARM, length: 0.1732860038313692, volume: 0.16176645637424114,
  height: 0.9242016806722689}
- {id: 3, label: LEG_B, length: 0.22561438860448074, volume: 0.24003094869658373,
  height: 0.3886000911992704}
- {id: 4, label: BODY, length: 0.08152499757870058, volume: 0.16837281276038565, height: 0.6476355247981547}
- {id: 5, label: LEG_A, length: 0.23296072870639442, volume: 0.2299726223068682, height: 0.2544313725490196}
- {id: 6, label: ARM_A, length: 0.15473487232894664, volume: 0.1017735983811451, height: 0.6574036511156186}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
