id: syn-2004
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+squat+lunge_l+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: squat
  left_arm_pose: lunge_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.18173640796176094, volume: 0.10429788810670619,
  height: 0.7916666666666667}
- {id: 1, label: LEG_B, length: 0.20665857334216953, volume: 0.26176361615413113,
  height: 0.2263271162123386}
- {id: 2, label: HEAD, length: 0.07782019501084964, volume: 0.11578362356428307, height: 0.7785467128027684}
- {id: 3, label: LOWBODY, length: 0.06705553837975006, volume: 0.049555390885513154,
  height: 0.4684873949579832}
- {id: 4, label: UNLABELED, length: 0.010983916405838566, volume: 0.0029640607632456465,
  height: 0.44117647058823534}
- {id: 5, label: BODY, length: 0.053701326165889, volume: 0.11921081882178584, height: 0.5452488687782806}
- {id: 6, label: LEG_A, length: 0.20324772340251474, volume: 0.2500926268988514, height: 0.2212885154061625}
- {id: 7, label: ARM_A, length: 0.16327770816172218, volume: 0.09457206372730641,
  height: 0.7401960784313726}
- {id: 8, label: UNLABELED, length: 0.01837645030475428, volume: 0.0011115227862171174,
  height: 0.7911764705882354}
- {id: 9, label: UNLABELED, length: 0.017142160864751215, volume: 0.0006483882919599851,
  height: 0.7794117647058825}
edges:
- [0, 2]
- [0, 5]
- [0, 7]
- [1, 4]
- [1, 6]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 7]
- [7, 8]
- [7, 9]
- [8, 9]
