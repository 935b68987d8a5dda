<parts robot="r">
  <part name="arm">
    <motor name="shoulder" joint="shoulder"/>
  </part>
  <part name="other">
    <motor name="shoulder" joint="shoulder"/>
  </part>
</parts>
