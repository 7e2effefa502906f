id: syn-0415
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: upper_arm_on_body_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.161562194867337, volume: 0.10532727876841289, height: 0.7562162162162162}
- {id: 1, label: LEG_B, length: 0.27903962589159215, volume: 0.2540702181858456, height: 0.2723787617404637}
- {id: 2, label: UNLABELED, length: 0.015049180090164871, volume: 0.009746372798759551,
  height: 0.7702702702702702}
- {id: 3, label: HEAD_UPARM, length: 0.09436239838662595, volume: 0.16757115959685456,
  height: 0.891891891891892}
- {id: 4, label: BODY, length: 0.07405619798393206, volume: 0.15416989699856018, height: 0.6682754182754183}
- {id: 5, label: ARM_A, length: 0.0965822845643642, volume: 0.08217964337135895, height: 0.7162162162162162}
- {id: 6, label: LEG_A, length: 0.2793481182159836, volume: 0.2269354302802082, height: 0.26596161378770067}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
