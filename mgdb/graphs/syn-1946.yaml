id: syn-1946
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+lunge_l+walk_l+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: lunge_l
  left_arm_pose: walk_l
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.16882215027798406, volume: 0.11150909605052314,
  height: 0.7436929683306496}
- {id: 1, label: BODY, length: 0.08289216179813515, volume: 0.19888773682722216, height: 0.6317934782608696}
- {id: 2, label: LEG_B, length: 0.2597425774641987, volume: 0.25497219342068056, height: 0.2615436467812605}
- {id: 3, label: HEAD, length: 0.08609476242512486, volume: 0.11716467150532565, height: 0.8899456521739131}
- {id: 4, label: LEG_A, length: 0.24612696309106016, volume: 0.22264115373739277,
  height: 0.2732919254658385}
- {id: 5, label: ARM_A, length: 0.15632138494349704, volume: 0.09482514845885569,
  height: 0.6780936454849499}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
