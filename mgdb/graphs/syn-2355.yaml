id: syn-2355
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+kick_r+arms_forward+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: kick_r
  left_arm_pose: arms_forward
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.16773295148995646, volume: 0.09753709422309258,
  height: 0.6843501326259945}
- {id: 1, label: BODY, length: 0.07179269831327113, volume: 0.17488890562627102, height: 0.666096866096866}
- {id: 2, label: UNLABELED, length: 0.012319686409797656, volume: 0.008285004142502073,
  height: 0.7692307692307692}
- {id: 3, label: HEAD, length: 0.09166831722280543, volume: 0.13075242901257816, height: 0.8910256410256411}
- {id: 4, label: LEG_B, length: 0.24925620956357614, volume: 0.2439557128869474, height: 0.40364265364265367}
- {id: 5, label: ARM_A, length: 0.16890004891864008, volume: 0.10567146192664006,
  height: 0.8367521367521367}
- {id: 6, label: LEG_A, length: 0.238330088081953, volume: 0.23890939218196883, height: 0.2701400254591743}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 5]
- [4, 6]
