<?xml version="1.0" encoding="utf-8"?>
<trajectorys xmlns="http://www.witsml.org/schemas/1series" version="1.4.1.1">
  <trajectory uidWell="W-205-26a" uidWellbore="W-205-26a-4" uid="TRAJ-PLAN-3">
    <nameWell>205/26a-4</nameWell>
    <nameWellbore>205/26a-4</nameWellbore>
    <name>Plan 3 (definitive)</name>
    <objectGrowing>false</objectGrowing>
    <mdMn uom="ft">0</mdMn>
    <mdMx uom="ft">17060.3675</mdMx>
    <magDeclUsed uom="dega">-2.41</magDeclUsed>
    <aziVertSect uom="dega">228.0</aziVertSect>
    <aziRef>grid north</aziRef>
    <definitive>true</definitive>
    <trajectoryStation uid="st-1">
      <typeTrajStation>tie in point</typeTrajStation>
      <md uom="ft">0.000000</md>
      <tvd uom="ft">0.0000</tvd>
      <incl uom="dega">0.00</incl>
      <azi uom="dega">0.00</azi>
      <dispNs uom="ft">0.0000</dispNs>
      <dispEw uom="ft">0.0000</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-2">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">196.850394</md>
      <tvd uom="ft">196.8504</tvd>
      <incl uom="dega">0.00</incl>
      <azi uom="dega">0.00</azi>
      <dispNs uom="ft">0.0000</dispNs>
      <dispEw uom="ft">0.0000</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-3">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">393.700787</md>
      <tvd uom="ft">393.7008</tvd>
      <incl uom="dega">0.00</incl>
      <azi uom="dega">0.00</azi>
      <dispNs uom="ft">0.0000</dispNs>
      <dispEw uom="ft">0.0000</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-4">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">590.551181</md>
      <tvd uom="ft">590.5512</tvd>
      <incl uom="dega">0.00</incl>
      <azi uom="dega">0.00</azi>
      <dispNs uom="ft">0.0000</dispNs>
      <dispEw uom="ft">0.0000</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-5">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">787.401575</md>
      <tvd uom="ft">787.4016</tvd>
      <incl uom="dega">0.00</incl>
      <azi uom="dega">0.00</azi>
      <dispNs uom="ft">0.0000</dispNs>
      <dispEw uom="ft">0.0000</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-6">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">984.251969</md>
      <tvd uom="ft">984.2520</tvd>
      <incl uom="dega">0.00</incl>
      <azi uom="dega">0.00</azi>
      <dispNs uom="ft">0.0000</dispNs>
      <dispEw uom="ft">0.0000</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-7">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">1181.102362</md>
      <tvd uom="ft">1181.1024</tvd>
      <incl uom="dega">0.00</incl>
      <azi uom="dega">0.00</azi>
      <dispNs uom="ft">0.0000</dispNs>
      <dispEw uom="ft">0.0000</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-8">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">1377.952756</md>
      <tvd uom="ft">1377.9528</tvd>
      <incl uom="dega">0.00</incl>
      <azi uom="dega">0.00</azi>
      <dispNs uom="ft">0.0000</dispNs>
      <dispEw uom="ft">0.0000</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-9">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">1574.803150</md>
      <tvd uom="ft">1574.8031</tvd>
      <incl uom="dega">0.00</incl>
      <azi uom="dega">0.00</azi>
      <dispNs uom="ft">0.0000</dispNs>
      <dispEw uom="ft">0.0000</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-10">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">1771.653543</md>
      <tvd uom="ft">1771.6535</tvd>
      <incl uom="dega">0.00</incl>
      <azi uom="dega">0.00</azi>
      <dispNs uom="ft">0.0000</dispNs>
      <dispEw uom="ft">0.0000</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-11">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">1968.503937</md>
      <tvd uom="ft">1968.5039</tvd>
      <incl uom="dega">0.00</incl>
      <azi uom="dega">0.00</azi>
      <dispNs uom="ft">0.0000</dispNs>
      <dispEw uom="ft">0.0000</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-12">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">2034.120735</md>
      <tvd uom="ft">2034.1207</tvd>
      <incl uom="dega">0.00</incl>
      <azi uom="dega">0.00</azi>
      <dispNs uom="ft">0.0000</dispNs>
      <dispEw uom="ft">0.0000</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-13">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">2132.545932</md>
      <tvd uom="ft">2132.5147</tvd>
      <incl uom="dega">2.50</incl>
      <azi uom="dega">226.00</azi>
      <dispNs uom="ft">-1.4914</dispNs>
      <dispEw uom="ft">-1.5444</dispEw>
      <dls uom="dega/ft">0.025400</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-14">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">2230.971129</md>
      <tvd uom="ft">2230.7214</tvd>
      <incl uom="dega">5.00</incl>
      <azi uom="dega">226.00</azi>
      <dispNs uom="ft">-5.9628</dispNs>
      <dispEw uom="ft">-6.1746</dispEw>
      <dls uom="dega/ft">0.025400</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-15">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">2329.396325</md>
      <tvd uom="ft">2328.5538</tvd>
      <incl uom="dega">7.50</incl>
      <azi uom="dega">226.00</azi>
      <dispNs uom="ft">-13.4056</dispNs>
      <dispEw uom="ft">-13.8819</dispEw>
      <dls uom="dega/ft">0.025400</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-16">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">2427.821522</md>
      <tvd uom="ft">2425.8258</tvd>
      <incl uom="dega">10.00</incl>
      <azi uom="dega">226.00</azi>
      <dispNs uom="ft">-23.8058</dispNs>
      <dispEw uom="ft">-24.6516</dispEw>
      <dls uom="dega/ft">0.025400</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-17">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">2526.246719</md>
      <tvd uom="ft">2522.3521</tvd>
      <incl uom="dega">12.50</incl>
      <azi uom="dega">226.00</azi>
      <dispNs uom="ft">-37.1434</dispNs>
      <dispEw uom="ft">-38.4631</dispEw>
      <dls uom="dega/ft">0.025400</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-18">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">2624.671916</md>
      <tvd uom="ft">2617.9490</tvd>
      <incl uom="dega">15.00</incl>
      <azi uom="dega">226.00</azi>
      <dispNs uom="ft">-53.3931</dispNs>
      <dispEw uom="ft">-55.2902</dispEw>
      <dls uom="dega/ft">0.025400</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-19">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">2723.097113</md>
      <tvd uom="ft">2712.4346</tvd>
      <incl uom="dega">17.50</incl>
      <azi uom="dega">226.00</azi>
      <dispNs uom="ft">-72.5241</dispNs>
      <dispEw uom="ft">-75.1009</dispEw>
      <dls uom="dega/ft">0.025400</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-20">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">2821.522310</md>
      <tvd uom="ft">2805.6290</tvd>
      <incl uom="dega">20.00</incl>
      <azi uom="dega">226.00</azi>
      <dispNs uom="ft">-94.4997</dispNs>
      <dispEw uom="ft">-97.8574</dispEw>
      <dls uom="dega/ft">0.025400</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-21">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">2919.947507</md>
      <tvd uom="ft">2897.3548</tvd>
      <incl uom="dega">22.50</incl>
      <azi uom="dega">226.00</azi>
      <dispNs uom="ft">-119.2784</dispNs>
      <dispEw uom="ft">-123.5164</dispEw>
      <dls uom="dega/ft">0.025400</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-22">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">3018.372703</md>
      <tvd uom="ft">2987.4374</tvd>
      <incl uom="dega">25.00</incl>
      <azi uom="dega">226.25</azi>
      <dispNs uom="ft">-146.7473</dispNs>
      <dispEw uom="ft">-152.0919</dispEw>
      <dls uom="dega/ft">0.025421</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-23">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">3116.797900</md>
      <tvd uom="ft">3075.7054</tvd>
      <incl uom="dega">27.50</incl>
      <azi uom="dega">226.88</azi>
      <dispNs uom="ft">-176.6667</dispNs>
      <dispEw uom="ft">-183.7075</dispEw>
      <dls uom="dega/ft">0.025557</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-24">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">3215.223097</md>
      <tvd uom="ft">3161.9908</tvd>
      <incl uom="dega">30.00</incl>
      <azi uom="dega">227.50</azi>
      <dispNs uom="ft">-208.8280</dispNs>
      <dispEw uom="ft">-218.4415</dispEw>
      <dls uom="dega/ft">0.025580</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-25">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">3313.648294</md>
      <tvd uom="ft">3246.1292</tvd>
      <incl uom="dega">32.50</incl>
      <azi uom="dega">228.12</azi>
      <dispNs uom="ft">-243.1092</dispNs>
      <dispEw uom="ft">-256.2764</dispEw>
      <dls uom="dega/ft">0.025609</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-26">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">3412.073491</md>
      <tvd uom="ft">3327.9605</tvd>
      <incl uom="dega">35.00</incl>
      <azi uom="dega">228.75</azi>
      <dispNs uom="ft">-279.3785</dispNs>
      <dispEw uom="ft">-297.1925</dispEw>
      <dls uom="dega/ft">0.025647</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-27">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">3510.498688</md>
      <tvd uom="ft">3407.3290</tvd>
      <incl uom="dega">37.50</incl>
      <azi uom="dega">229.38</azi>
      <dispNs uom="ft">-317.5005</dispNs>
      <dispEw uom="ft">-341.1620</dispEw>
      <dls uom="dega/ft">0.025680</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-28">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">3608.923885</md>
      <tvd uom="ft">3484.0835</tvd>
      <incl uom="dega">40.00</incl>
      <azi uom="dega">230.00</azi>
      <dispNs uom="ft">-357.3447</dispNs>
      <dispEw uom="ft">-388.1421</dispEw>
      <dls uom="dega/ft">0.025704</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-29">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">3707.349081</md>
      <tvd uom="ft">3558.0779</tvd>
      <incl uom="dega">42.50</incl>
      <azi uom="dega">230.62</azi>
      <dispNs uom="ft">-398.7792</dispNs>
      <dispEw uom="ft">-438.0816</dispEw>
      <dls uom="dega/ft">0.025737</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-30">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">3805.774278</md>
      <tvd uom="ft">3629.1714</tvd>
      <incl uom="dega">45.00</incl>
      <azi uom="dega">231.25</azi>
      <dispNs uom="ft">-441.6617</dispNs>
      <dispEw uom="ft">-490.9279</dispEw>
      <dls uom="dega/ft">0.025783</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-31">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">3904.199475</md>
      <tvd uom="ft">3697.2287</tvd>
      <incl uom="dega">47.50</incl>
      <azi uom="dega">231.88</azi>
      <dispNs uom="ft">-485.8483</dispNs>
      <dispEw uom="ft">-546.6207</dispEw>
      <dls uom="dega/ft">0.025817</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-32">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">4002.624672</md>
      <tvd uom="ft">3763.4063</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-530.7627</dispNs>
      <dispEw uom="ft">-603.9851</dispEw>
      <dls uom="dega/ft">0.005160</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-33">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">4297.900262</md>
      <tvd uom="ft">3960.9843</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-665.8588</dispNs>
      <dispEw uom="ft">-776.9003</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-34">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">4593.175853</md>
      <tvd uom="ft">4158.5622</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-800.9550</dispNs>
      <dispEw uom="ft">-949.8155</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-35">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">4888.451444</md>
      <tvd uom="ft">4356.1401</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-936.0511</dispNs>
      <dispEw uom="ft">-1122.7307</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-36">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">5183.727034</md>
      <tvd uom="ft">4553.7181</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-1071.1473</dispNs>
      <dispEw uom="ft">-1295.6459</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-37">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">5479.002625</md>
      <tvd uom="ft">4751.2960</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-1206.2434</dispNs>
      <dispEw uom="ft">-1468.5611</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-38">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">5774.278215</md>
      <tvd uom="ft">4948.8739</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-1341.3396</dispNs>
      <dispEw uom="ft">-1641.4762</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-39">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">6069.553806</md>
      <tvd uom="ft">5146.4519</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-1476.4357</dispNs>
      <dispEw uom="ft">-1814.3914</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-40">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">6364.829396</md>
      <tvd uom="ft">5344.0298</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-1611.5319</dispNs>
      <dispEw uom="ft">-1987.3066</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-41">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">6660.104987</md>
      <tvd uom="ft">5541.6077</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-1746.6280</dispNs>
      <dispEw uom="ft">-2160.2218</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-42">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">6955.380577</md>
      <tvd uom="ft">5739.1857</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-1881.7242</dispNs>
      <dispEw uom="ft">-2333.1370</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-43">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">7250.656168</md>
      <tvd uom="ft">5936.7636</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-2016.8203</dispNs>
      <dispEw uom="ft">-2506.0522</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-44">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">7545.931759</md>
      <tvd uom="ft">6134.3415</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-2151.9165</dispNs>
      <dispEw uom="ft">-2678.9674</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-45">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">7841.207349</md>
      <tvd uom="ft">6331.9195</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-2287.0126</dispNs>
      <dispEw uom="ft">-2851.8826</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-46">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">8136.482940</md>
      <tvd uom="ft">6529.4974</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-2422.1088</dispNs>
      <dispEw uom="ft">-3024.7978</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-47">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">8431.758530</md>
      <tvd uom="ft">6727.0754</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-2557.2050</dispNs>
      <dispEw uom="ft">-3197.7130</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-48">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">8727.034121</md>
      <tvd uom="ft">6924.6533</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-2692.3011</dispNs>
      <dispEw uom="ft">-3370.6282</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-49">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">9022.309711</md>
      <tvd uom="ft">7122.2312</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-2827.3973</dispNs>
      <dispEw uom="ft">-3543.5433</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-50">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">9317.585302</md>
      <tvd uom="ft">7319.8092</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-2962.4934</dispNs>
      <dispEw uom="ft">-3716.4585</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-51">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">9612.860892</md>
      <tvd uom="ft">7517.3871</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-3097.5896</dispNs>
      <dispEw uom="ft">-3889.3737</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-52">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">9908.136483</md>
      <tvd uom="ft">7714.9650</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-3232.6857</dispNs>
      <dispEw uom="ft">-4062.2889</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-53">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">10203.412073</md>
      <tvd uom="ft">7912.5430</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-3367.7819</dispNs>
      <dispEw uom="ft">-4235.2041</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-54">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">10498.687664</md>
      <tvd uom="ft">8110.1209</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-3502.8780</dispNs>
      <dispEw uom="ft">-4408.1193</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-55">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">10793.963255</md>
      <tvd uom="ft">8307.6988</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-3637.9742</dispNs>
      <dispEw uom="ft">-4581.0345</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-56">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">11089.238845</md>
      <tvd uom="ft">8505.2768</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-3773.0703</dispNs>
      <dispEw uom="ft">-4753.9497</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-57">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">11384.514436</md>
      <tvd uom="ft">8702.8547</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-3908.1665</dispNs>
      <dispEw uom="ft">-4926.8649</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-58">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">11679.790026</md>
      <tvd uom="ft">8900.4326</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-4043.2626</dispNs>
      <dispEw uom="ft">-5099.7801</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-59">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">11975.065617</md>
      <tvd uom="ft">9098.0106</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-4178.3588</dispNs>
      <dispEw uom="ft">-5272.6953</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-60">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">12270.341207</md>
      <tvd uom="ft">9295.5885</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-4313.4550</dispNs>
      <dispEw uom="ft">-5445.6104</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-61">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">12565.616798</md>
      <tvd uom="ft">9493.1664</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-4448.5511</dispNs>
      <dispEw uom="ft">-5618.5256</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-62">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">12860.892388</md>
      <tvd uom="ft">9690.7444</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-4583.6473</dispNs>
      <dispEw uom="ft">-5791.4408</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-63">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">13156.167979</md>
      <tvd uom="ft">9888.3223</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-4718.7434</dispNs>
      <dispEw uom="ft">-5964.3560</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-64">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">13451.443570</md>
      <tvd uom="ft">10085.9002</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-4853.8396</dispNs>
      <dispEw uom="ft">-6137.2712</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-65">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">13746.719160</md>
      <tvd uom="ft">10283.4782</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-4988.9357</dispNs>
      <dispEw uom="ft">-6310.1864</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-66">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">14041.994751</md>
      <tvd uom="ft">10481.0561</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-5124.0319</dispNs>
      <dispEw uom="ft">-6483.1016</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-67">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">14337.270341</md>
      <tvd uom="ft">10678.6341</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-5259.1280</dispNs>
      <dispEw uom="ft">-6656.0168</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-68">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">14632.545932</md>
      <tvd uom="ft">10876.2120</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-5394.2242</dispNs>
      <dispEw uom="ft">-6828.9320</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-69">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">14927.821522</md>
      <tvd uom="ft">11073.7899</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-5529.3203</dispNs>
      <dispEw uom="ft">-7001.8472</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-70">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">15223.097113</md>
      <tvd uom="ft">11271.3679</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-5664.4165</dispNs>
      <dispEw uom="ft">-7174.7624</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-71">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">15518.372703</md>
      <tvd uom="ft">11468.9458</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-5799.5126</dispNs>
      <dispEw uom="ft">-7347.6776</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-72">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">15813.648294</md>
      <tvd uom="ft">11666.5237</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-5934.6088</dispNs>
      <dispEw uom="ft">-7520.5927</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-73">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">16108.923885</md>
      <tvd uom="ft">11864.1017</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-6069.7049</dispNs>
      <dispEw uom="ft">-7693.5079</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-74">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">16404.199475</md>
      <tvd uom="ft">12061.6796</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-6204.8011</dispNs>
      <dispEw uom="ft">-7866.4231</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-75">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">16699.475066</md>
      <tvd uom="ft">12259.2575</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-6339.8973</dispNs>
      <dispEw uom="ft">-8039.3383</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-76">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">16994.750656</md>
      <tvd uom="ft">12456.8355</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-6474.9934</dispNs>
      <dispEw uom="ft">-8212.2535</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <trajectoryStation uid="st-77">
      <typeTrajStation>magnetic MWD</typeTrajStation>
      <md uom="ft">17060.367454</md>
      <tvd uom="ft">12500.7417</tvd>
      <incl uom="dega">48.00</incl>
      <azi uom="dega">232.00</azi>
      <dispNs uom="ft">-6505.0148</dispNs>
      <dispEw uom="ft">-8250.6791</dispEw>
      <dls uom="dega/ft">0.000000</dls>
    </trajectoryStation>
    <commonData>
      <sourceName>planning export</sourceName>
    </commonData>
  </trajectory>
</trajectorys>
