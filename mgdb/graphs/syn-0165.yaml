id: syn-0165
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1715321681370463, volume: 0.09010408575423333, height: 0.8296547821165816}
- {id: 1, label: LEG_B, length: 0.22841535393874976, volume: 0.2631660711511573, height: 0.2444598337950138}
- {id: 2, label: LOWBODY, length: 0.06287221347639939, volume: 0.0478483765729377,
  height: 0.527046783625731}
- {id: 3, label: BODY, length: 0.06931008550460517, volume: 0.15799285381388842, height: 0.6058897243107769}
- {id: 4, label: HEAD, length: 0.07483556684501134, volume: 0.10455180984930867, height: 0.8760233918128657}
- {id: 5, label: LEG_A, length: 0.22150244396114177, volume: 0.2494951064160323, height: 0.2444598337950138}
- {id: 6, label: ARM_A, length: 0.1715321681370463, volume: 0.08684169644244213, height: 0.8296547821165816}
edges:
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
