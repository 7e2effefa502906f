id: syn-2302
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM*2/c6
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: squat
nodes:
- {id: 0, label: LOWARM_A, length: 0.07346480238981418, volume: 0.060040398411924496,
  height: 0.5686475409836066}
- {id: 1, label: ARM_B, length: 0.06148941669024304, volume: 0.048129832137633215,
  height: 0.7494145199063231}
- {id: 2, label: LOWBODY, length: 0.06054995882703654, volume: 0.03642822316639967,
  height: 0.6744730679156908}
- {id: 3, label: LEG_B, length: 0.1386811094351694, volume: 0.19189245664135962, height: 0.25361620057859213}
- {id: 4, label: LOWBODY, length: 0.06843290035098393, volume: 0.03803022915650902,
  height: 0.6738875878220141}
- {id: 5, label: LOWARM_B, length: 0.018067490955234675, volume: 0.028557498084558056,
  height: 0.47540983606557374}
- {id: 6, label: UNLABELED, length: 0.00919032178815175, volume: 0.004597060667270321,
  height: 0.7377049180327868}
- {id: 7, label: UNLABELED, length: 0.015123997207877717, volume: 0.0069652434352580625,
  height: 0.6967213114754098}
- {id: 8, label: LOWBODY, length: 0.036924571167562904, volume: 0.06199066657379676,
  height: 0.5619307832422586}
- {id: 9, label: HEAD, length: 0.07852535309155809, volume: 0.1229365466323048, height: 0.8503019844693701}
- {id: 10, label: LOWARM_A, length: 0.016142756487190667, volume: 0.02026885839660096,
  height: 0.4767759562841529}
- {id: 11, label: UNLABELED, length: 0.019277762002356983, volume: 0.007592115344431288,
  height: 0.7021857923497267}
- {id: 12, label: LOWBODY, length: 0.06695876540722459, volume: 0.035104826913700635,
  height: 0.667717528373266}
- {id: 13, label: BODY, length: 0.0633998094884531, volume: 0.035731698822873866,
  height: 0.6756440281030445}
- {id: 14, label: LEG_A, length: 0.14004656669753235, volume: 0.189176011701609, height: 0.24904785560523268}
- {id: 15, label: LOWARM_B, length: 0.0740222888881953, volume: 0.06178170927073902,
  height: 0.5689890710382514}
- {id: 16, label: ARM_A, length: 0.05970212912541487, volume: 0.05077662464303128,
  height: 0.7477931904161413}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 6]
- [2, 7]
- [3, 5]
- [4, 6]
- [4, 7]
- [4, 8]
- [4, 9]
- [4, 11]
- [4, 12]
- [5, 8]
- [5, 10]
- [6, 7]
- [7, 8]
- [7, 9]
- [7, 11]
- [7, 12]
- [8, 9]
- [8, 10]
- [8, 11]
- [8, 12]
- [9, 11]
- [9, 12]
- [10, 14]
- [10, 15]
- [11, 12]
- [11, 13]
- [11, 16]
- [12, 13]
- [12, 16]
- [13, 15]
- [13, 16]
- [14, 15]
- [15, 16]
