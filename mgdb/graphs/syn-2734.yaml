id: syn-2734
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.19051018029720318, volume: 0.14312936692780012,
  height: 0.7447416552354824}
- {id: 1, label: LEG_B, length: 0.22141493624154154, volume: 0.19849671818759265,
  height: 0.2779567006620147}
- {id: 2, label: LOWBODY, length: 0.016314980770378667, volume: 0.01937327969510904,
  height: 0.5802469135802469}
- {id: 3, label: BODY, length: 0.061586596428355386, volume: 0.160702943044675, height: 0.6916323731138547}
- {id: 4, label: HEAD, length: 0.07220795303978408, volume: 0.11232267626508574, height: 0.9005083514887436}
- {id: 5, label: LOWBODY, length: 0.019231642808357916, volume: 0.026042769426212153,
  height: 0.5751028806584363}
- {id: 6, label: ARM_A, length: 0.19316281925814197, volume: 0.145034935422401, height: 0.7397397397397397}
- {id: 7, label: LEG_A, length: 0.22557089115623719, volume: 0.19489731103112432,
  height: 0.2632905013857395}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
