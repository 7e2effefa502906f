id: syn-0607
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_C, length: 0.2681160413443991, volume: 0.20512547851977883, height: 0.7954337899543381}
- {id: 1, label: LEG_B, length: 0.2576921111355277, volume: 0.2475542322415993, height: 0.26997716894977175}
- {id: 2, label: LOWBODY, length: 0.07372512543010229, volume: 0.05827307528711187,
  height: 0.6898238747553818}
- {id: 3, label: BODY, length: 0.038184095258941356, volume: 0.027116120799659717,
  height: 0.8569254185692542}
- {id: 4, label: LOWBODY, length: 0.035650492747453806, volume: 0.06348362398979158,
  height: 0.636986301369863}
- {id: 5, label: LOWBODY, length: 0.03741359244041603, volume: 0.05338153977031051,
  height: 0.7345890410958903}
- {id: 6, label: LOWBODY, length: 0.019092047629470688, volume: 0.010421097405359422,
  height: 0.8253424657534247}
- {id: 7, label: HEAD, length: 0.0583255954103327, volume: 0.10325393449595918, height: 0.9246575342465753}
- {id: 8, label: LEG_A, length: 0.2118008986033562, volume: 0.23139089749042963, height: 0.4537671232876712}
edges:
- [0, 5]
- [0, 6]
- [1, 4]
- [1, 8]
- [2, 4]
- [2, 5]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 8]
- [5, 6]
- [6, 7]
