id: syn-0205
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_C, length: 0.30095757027438697, volume: 0.18670268647756263,
  height: 0.7964383561643836}
- {id: 1, label: LEG_B, length: 0.22043290201723126, volume: 0.23577967882335282,
  height: 0.40288022479803315}
- {id: 2, label: LOWBODY, length: 0.05553978972451542, volume: 0.03767071889539246,
  height: 0.684931506849315}
- {id: 3, label: BODY, length: 0.03163339633979027, volume: 0.019510730901996093,
  height: 0.857795172863666}
- {id: 4, label: LOWBODY, length: 0.045395162067443186, volume: 0.10625844214317873,
  height: 0.6301369863013699}
- {id: 5, label: HEAD, length: 0.045980066357647065, volume: 0.08674771124118263,
  height: 0.9374429223744292}
- {id: 6, label: LOWBODY, length: 0.03713934065182666, volume: 0.07579168542698483,
  height: 0.7345890410958903}
- {id: 7, label: LOWBODY, length: 0.027119550974543313, volume: 0.020561308719795883,
  height: 0.8337899543378996}
- {id: 8, label: LEG_A, length: 0.2358022215926159, volume: 0.23097703737055375, height: 0.26891006551518754}
edges:
- [0, 6]
- [0, 7]
- [1, 4]
- [1, 8]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 7]
- [4, 6]
- [4, 8]
- [5, 7]
- [6, 7]
