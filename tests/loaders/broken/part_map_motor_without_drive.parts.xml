<parts robot="r">
  <part name="arm">
    <motor name="shoulder"/>
  </part>
</parts>
