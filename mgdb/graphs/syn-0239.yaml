id: syn-0239
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+squat+a_pose+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: squat
  left_arm_pose: a_pose
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.20027848714646326, volume: 0.10118168389955685,
  height: 0.5844054580896686}
- {id: 1, label: LEG_B, length: 0.13892138893058864, volume: 0.06898079763663219,
  height: 0.14518179506737858}
- {id: 2, label: LEG_A, length: 0.09790164724106695, volume: 0.1813884785819793, height: 0.39571150097465885}
- {id: 3, label: HEAD, length: 0.08137780297223508, volume: 0.10945347119645493, height: 0.8760233918128657}
- {id: 4, label: BODY, length: 0.07537821862834387, volume: 0.1952732644017725, height: 0.5976608187134502}
- {id: 5, label: LEG_A, length: 0.23060154210964479, volume: 0.24564254062038401,
  height: 0.2442289935364727}
- {id: 6, label: ARM_A, length: 0.1755409129716572, volume: 0.09807976366322008, height: 0.674812030075188}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
