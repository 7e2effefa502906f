id: syn-3190
topology: ARM*2+BODY+HEAD+LEG*2/c3
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+squat+knee_raised_l+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: squat
  left_arm_pose: knee_raised_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.02035508330371128, volume: 0.0005767844268204759,
  height: 0.9907407407407408}
- {id: 1, label: UNLABELED, length: 0.01655495709629078, volume: 0.0018745493871665465,
  height: 0.9583333333333331}
- {id: 2, label: UNLABELED, length: 0.015140040408769023, volume: 0.0010093727469358328,
  height: 0.9386574074074073}
- {id: 3, label: ARM_B, length: 0.1565689836246798, volume: 0.09589041095890412, height: 0.7640291806958474}
- {id: 4, label: LEG_B, length: 0.20696633129108516, volume: 0.264816149963951, height: 0.22577519379844954}
- {id: 5, label: BODY, length: 0.055634340762821824, volume: 0.15565969718817593,
  height: 0.5287037037037037}
- {id: 6, label: HEAD, length: 0.07931527697615431, volume: 0.1151405912040375, height: 0.7770467836257309}
- {id: 7, label: LEG_A, length: 0.21480339289390757, volume: 0.26575342465753427,
  height: 0.22032828282828276}
- {id: 8, label: ARM_A, length: 0.1499412451405067, volume: 0.09567411679884644, height: 0.6287037037037038}
- {id: 9, label: UNLABELED, length: 0.017813116175044854, volume: 0.0011535688536409518,
  height: 0.46527777777777773}
- {id: 10, label: UNLABELED, length: 0.016724011547579645, volume: 0.0010093727469358328,
  height: 0.4675925925925926}
- {id: 11, label: UNLABELED, length: 0.028241293985503544, volume: 0.0010814708002883922,
  height: 0.4361111111111111}
- {id: 12, label: UNLABELED, length: 0.021941926793945233, volume: 0.00036049026676279744,
  height: 0.4340277777777778}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 6]
- [3, 8]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
- [8, 9]
- [8, 10]
- [9, 10]
- [10, 11]
- [10, 12]
- [11, 12]
