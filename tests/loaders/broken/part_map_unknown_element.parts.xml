<parts robot="r">
  <part name="arm">
    <motor name="shoulder" joint="shoulder"/>
  </part>
  <camera name="left"/>
</parts>
