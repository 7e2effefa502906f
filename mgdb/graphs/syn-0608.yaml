id: syn-0608
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: squat
nodes:
- {id: 0, label: ARM_C, length: 0.3094333150907659, volume: 0.19216080402010052, height: 0.7353490108249348}
- {id: 1, label: LEG_B, length: 0.2253444610488266, volume: 0.2469346733668342, height: 0.2591275486012329}
- {id: 2, label: LOWBODY, length: 0.057057021114147816, volume: 0.06633165829145729,
  height: 0.5334928229665072}
- {id: 3, label: BODY, length: 0.036498364465709074, volume: 0.02814070351758794,
  height: 0.8333333333333334}
- {id: 4, label: LOWBODY, length: 0.06251922867101238, volume: 0.11537688442211057,
  height: 0.6059941520467836}
- {id: 5, label: LOWBODY, length: 0.036730956824719885, volume: 0.021105527638190957,
  height: 0.7777777777777779}
- {id: 6, label: HEAD, length: 0.05048522180656691, volume: 0.09507537688442212, height: 0.912280701754386}
- {id: 7, label: LEG_A, length: 0.2219314309782514, volume: 0.23487437185929652, height: 0.2591275486012329}
edges:
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 4]
- [1, 7]
- [2, 4]
- [2, 7]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
